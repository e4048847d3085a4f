<!-- An upright two-hinge finger (hard rig for the gains and the stability check).

     Proximal link 0.12 m, 0.3 kg; distal link 0.08 m, 0.15 kg (solid rods), pointing up (+z) at
     home: an inverted chain that gravity tips over. Both hinges flex about +y.
     Muscles: prox_flex, prox_ext (base joint only, over via points beside it), dist_ext (distal joint only, over a via point behind it), long_flex and
     long_ext (over via points across both joints). Parameters are the reference rig's. -->
<mujoco model="finger">
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <site name="o_prox_flex" pos="0.015 0 -0.05" size="0.003"/>
    <site name="o_prox_ext" pos="-0.015 0 -0.05" size="0.003"/>
    <site name="o_long_flex" pos="0.015 0 -0.06" size="0.003"/>
    <site name="o_long_ext" pos="-0.015 0 -0.06" size="0.003"/>
    <body name="proximal">
      <joint name="base" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0.06" mass="0.3" diaginertia="0.00036 0.00036 0.00001"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.12" size="0.01" contype="0" conaffinity="0" mass="0"/>
      <site name="v_prox_flex" pos="0.015 0 0.008" size="0.003"/>
      <site name="i_prox_flex" pos="0.012 0 0.04" size="0.003"/>
      <site name="v_prox_ext" pos="-0.015 0 0.008" size="0.003"/>
      <site name="i_prox_ext" pos="-0.012 0 0.04" size="0.003"/>
      <site name="v_long_flex" pos="0.012 0 0.1" size="0.003"/>
      <site name="v_long_ext" pos="-0.012 0 0.1" size="0.003"/>
      <site name="o_dist_ext" pos="-0.012 0 0.06" size="0.003"/>
      <site name="v_dist_ext" pos="-0.014 0 0.112" size="0.003"/>
      <body name="distal" pos="0 0 0.12">
        <joint name="tip" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0.04" mass="0.15" diaginertia="0.00008 0.00008 0.000003"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.08" size="0.008" contype="0" conaffinity="0" mass="0"/>
        <site name="i_long_flex" pos="0.01 0 0.03" size="0.003"/>
        <site name="i_long_ext" pos="-0.01 0 0.03" size="0.003"/>
        <site name="i_dist_ext" pos="-0.01 0 0.015" size="0.003"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="prox_flex" width="0.001"><site site="o_prox_flex"/><site site="v_prox_flex"/><site site="i_prox_flex"/></spatial>
    <spatial name="prox_ext" width="0.001"><site site="o_prox_ext"/><site site="v_prox_ext"/><site site="i_prox_ext"/></spatial>
    <spatial name="dist_ext" width="0.001"><site site="o_dist_ext"/><site site="v_dist_ext"/><site site="i_dist_ext"/></spatial>
    <spatial name="long_flex" width="0.001"><site site="o_long_flex"/><site site="v_long_flex"/><site site="i_long_flex"/></spatial>
    <spatial name="long_ext" width="0.001"><site site="o_long_ext"/><site site="v_long_ext"/><site site="i_long_ext"/></spatial>
  </tendon>
</mujoco>
