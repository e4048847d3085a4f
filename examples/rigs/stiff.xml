<!-- Stiff springs on small moment arms (hard rig): a two-hinge wrist hanging down, each hinge
     moved by an antagonist pair whose tendons pass 5 mm from its axis, springs ten times the
     reference stiffness (50 kN/m).

     Links 0.08 m, 0.2 kg and 0.12 m, 0.3 kg (solid rods) along -z at home; hinges about +y and
     +x. Muscles: fy, ey (about y), fx, ex (about x). -->
<mujoco model="stiff">
  <option gravity="0 0 -9.81"/>
  <custom>
    <numeric name="msk:K" data="50000"/>
  </custom>
  <worldbody>
    <site name="o_fy" pos="0.005 0 0.06" size="0.002"/>
    <site name="o_ey" pos="-0.005 0 0.06" size="0.002"/>
    <site name="o_fx" pos="0 0.005 0.08" size="0.002"/>
    <site name="o_ex" pos="0 -0.005 0.08" size="0.002"/>
    <body name="carpal">
      <joint name="flex" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 -0.04" mass="0.2" diaginertia="0.00011 0.00011 0.00001"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.08" size="0.01" contype="0" conaffinity="0" mass="0"/>
      <site name="v_fy" pos="0.005 0 -0.005" size="0.002"/>
      <site name="v_ey" pos="-0.005 0 -0.005" size="0.002"/>
      <site name="i_fy" pos="0.005 0 -0.03" size="0.002"/>
      <site name="i_ey" pos="-0.005 0 -0.03" size="0.002"/>
      <site name="v1_fx" pos="0 0.005 -0.04" size="0.002"/>
      <site name="v1_ex" pos="0 -0.005 -0.04" size="0.002"/>
      <body name="hand" pos="0 0 -0.08">
        <joint name="deviate" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 -0.06" mass="0.3" diaginertia="0.00036 0.00036 0.00002"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.12" size="0.012" contype="0" conaffinity="0" mass="0"/>
        <site name="v2_fx" pos="0 0.005 -0.005" size="0.002"/>
        <site name="v2_ex" pos="0 -0.005 -0.005" size="0.002"/>
        <site name="i_fx" pos="0 0.005 -0.04" size="0.002"/>
        <site name="i_ex" pos="0 -0.005 -0.04" size="0.002"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="fy" width="0.001"><site site="o_fy"/><site site="v_fy"/><site site="i_fy"/></spatial>
    <spatial name="ey" width="0.001"><site site="o_ey"/><site site="v_ey"/><site site="i_ey"/></spatial>
    <spatial name="fx" width="0.001"><site site="o_fx"/><site site="v1_fx"/><site site="v2_fx"/><site site="i_fx"/></spatial>
    <spatial name="ex" width="0.001"><site site="o_ex"/><site site="v1_ex"/><site site="v2_ex"/><site site="i_ex"/></spatial>
  </tendon>
</mujoco>
