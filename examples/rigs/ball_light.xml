<!-- A ball joint under a light hinge (hard rig): a shoulder like the arm's with a forearm of
     50 g, so the elbow's inertia is about fifty times smaller than the shoulder's.

     Upper arm 0.25 m, 0.8 kg; forearm 0.2 m, 0.05 kg (solid rods), hanging along -z; the elbow
     flexes about -y. Muscles: sh1 ... sh5 around the shoulder, flexor and extensor at the elbow. -->
<mujoco model="ball_light">
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <site name="o_sh1" pos="0.10392 0.06 0.03" size="0.006"/>
    <site name="o_sh2" pos="-0.10392 0.06 0.03" size="0.006"/>
    <site name="o_sh3" pos="0 0.12 0.03" size="0.006"/>
    <site name="o_sh4" pos="-0.10392 -0.06 0.03" size="0.006"/>
    <site name="o_sh5" pos="0.10392 -0.06 0.03" size="0.006"/>
    <body name="upper_arm">
      <joint name="shoulder" type="ball"/>
      <inertial pos="0 0 -0.125" mass="0.8" diaginertia="0.0043 0.0043 0.0004"/>
      <geom type="cylinder" fromto="0 0 0 0 0 -0.25" size="0.035" contype="0" conaffinity="0" mass="0"/>
      <site name="i_sh1" pos="0.006946 0.039392 -0.1" size="0.006"/>
      <site name="i_sh2" pos="-0.006946 0.039392 -0.1" size="0.006"/>
      <site name="i_sh3" pos="0 0.04 -0.1" size="0.006"/>
      <site name="i_sh4" pos="-0.034641 -0.02 -0.1" size="0.006"/>
      <site name="i_sh5" pos="0.034641 -0.02 -0.1" size="0.006"/>
      <site name="o_flexor" pos="0.025 0 -0.12" size="0.004"/>
      <site name="o_extensor" pos="-0.025 0 -0.12" size="0.004"/>
      <site name="v_flexor" pos="0.02 0 -0.24" size="0.004"/>
      <site name="v_extensor" pos="-0.02 0 -0.24" size="0.004"/>
      <body name="forearm" pos="0 0 -0.25">
        <joint name="elbow" type="hinge" axis="0 -1 0"/>
        <inertial pos="0 0 -0.1" mass="0.05" diaginertia="0.00017 0.00017 0.000005"/>
        <geom type="cylinder" fromto="0 0 0 0 0 -0.2" size="0.015" contype="0" conaffinity="0" mass="0"/>
        <site name="i_flexor" pos="0.015 0 -0.04" size="0.004"/>
        <site name="i_extensor" pos="-0.015 0 -0.04" size="0.004"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="sh1" width="0.002"><site site="o_sh1"/><site site="i_sh1"/></spatial>
    <spatial name="sh2" width="0.002"><site site="o_sh2"/><site site="i_sh2"/></spatial>
    <spatial name="sh3" width="0.002"><site site="o_sh3"/><site site="i_sh3"/></spatial>
    <spatial name="sh4" width="0.002"><site site="o_sh4"/><site site="i_sh4"/></spatial>
    <spatial name="sh5" width="0.002"><site site="o_sh5"/><site site="i_sh5"/></spatial>
    <spatial name="flexor" width="0.002"><site site="o_flexor"/><site site="v_flexor"/><site site="i_flexor"/></spatial>
    <spatial name="extensor" width="0.002"><site site="o_extensor"/><site site="v_extensor"/><site site="i_extensor"/></spatial>
  </tendon>
</mujoco>
