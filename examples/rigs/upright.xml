<!-- An upright three-hinge chain (hard rig): an inverted pendulum of three links that gravity
     tips over, each hinge held by an antagonist pair over via points beside it.

     Links 0.20, 0.15, 0.10 m; 0.5, 0.3, 0.1 kg (solid rods), pointing up (+z) at home; all hinges
     about +y. Muscles: f1, e1 (base), f2, e2 (middle), f3, e3 (top). Parameters are the reference
     rig's. -->
<mujoco model="upright">
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <site name="o_f1" pos="0.02 0 -0.08" size="0.003"/>
    <site name="o_e1" pos="-0.02 0 -0.08" size="0.003"/>
    <body name="link1">
      <joint name="j1" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0.1" mass="0.5" diaginertia="0.00167 0.00167 0.00003"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.2" size="0.012" contype="0" conaffinity="0" mass="0"/>
      <site name="v_f1" pos="0.02 0 0.01" size="0.003"/>
      <site name="v_e1" pos="-0.02 0 0.01" size="0.003"/>
      <site name="i_f1" pos="0.015 0 0.06" size="0.003"/>
      <site name="i_e1" pos="-0.015 0 0.06" size="0.003"/>
      <site name="o_f2" pos="0.015 0 0.1" size="0.003"/>
      <site name="o_e2" pos="-0.015 0 0.1" size="0.003"/>
      <body name="link2" pos="0 0 0.2">
        <joint name="j2" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0.075" mass="0.3" diaginertia="0.00056 0.00056 0.00001"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.15" size="0.01" contype="0" conaffinity="0" mass="0"/>
        <site name="v_f2" pos="0.016 0 0.008" size="0.003"/>
        <site name="v_e2" pos="-0.016 0 0.008" size="0.003"/>
        <site name="i_f2" pos="0.012 0 0.05" size="0.003"/>
        <site name="i_e2" pos="-0.012 0 0.05" size="0.003"/>
        <site name="o_f3" pos="0.012 0 0.08" size="0.003"/>
        <site name="o_e3" pos="-0.012 0 0.08" size="0.003"/>
        <body name="link3" pos="0 0 0.15">
          <joint name="j3" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0.05" mass="0.1" diaginertia="0.000085 0.000085 0.000002"/>
          <geom type="capsule" fromto="0 0 0 0 0 0.1" size="0.008" contype="0" conaffinity="0" mass="0"/>
          <site name="v_f3" pos="0.013 0 0.006" size="0.003"/>
          <site name="v_e3" pos="-0.013 0 0.006" size="0.003"/>
          <site name="i_f3" pos="0.01 0 0.03" size="0.003"/>
          <site name="i_e3" pos="-0.01 0 0.03" size="0.003"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="f1" width="0.001"><site site="o_f1"/><site site="v_f1"/><site site="i_f1"/></spatial>
    <spatial name="e1" width="0.001"><site site="o_e1"/><site site="v_e1"/><site site="i_e1"/></spatial>
    <spatial name="f2" width="0.001"><site site="o_f2"/><site site="v_f2"/><site site="i_f2"/></spatial>
    <spatial name="e2" width="0.001"><site site="o_e2"/><site site="v_e2"/><site site="i_e2"/></spatial>
    <spatial name="f3" width="0.001"><site site="o_f3"/><site site="v_f3"/><site site="i_f3"/></spatial>
    <spatial name="e3" width="0.001"><site site="o_e3"/><site site="v_e3"/><site site="i_e3"/></spatial>
  </tendon>
</mujoco>
