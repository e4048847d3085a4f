<!-- This project's own (MIT): an arm whose elbow follows its wrist by a cubic joint equality
     (the coupled joint comes before its source in MuJoCo's order), on a ball shoulder; for the
     coupled-joint tests (tests/plant/test_couplings.py). -->
<mujoco model="coupled_arm">
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <site name="o1" pos="-0.04 0.03 0.04"/>
    <site name="o2" pos="-0.04 -0.03 0.04"/>
    <site name="o3" pos="-0.04 0.03 -0.04"/>
    <site name="o4" pos="-0.04 -0.03 -0.04"/>
    <site name="o5" pos="0 0.05 0"/>
    <site name="o6" pos="0 -0.05 0"/>
    <body name="upper">
      <joint name="shoulder" type="ball"/>
      <inertial pos="0.1 0 0" mass="0.5" diaginertia="0.0005 0.002 0.002"/>
      <site name="u1" pos="0.06 0.02 0.02"/>
      <site name="u2" pos="0.06 -0.02 0.02"/>
      <site name="u3" pos="0.06 0.02 -0.02"/>
      <site name="u4" pos="0.06 -0.02 -0.02"/>
      <site name="u5" pos="0.15 0.0 0.02"/>
      <site name="u6" pos="0.15 0.0 -0.02"/>
      <body name="fore" pos="0.2 0 0">
        <joint name="elbow" type="hinge" axis="0 1 0" range="-1 1.5"/>
        <inertial pos="0.075 0 0" mass="0.3" diaginertia="0.0002 0.0008 0.0008"/>
        <site name="f1" pos="0.1 0 0.02"/>
        <site name="f2" pos="0.1 0 -0.02"/>
        <body name="hand" pos="0.15 0 0">
          <joint name="wrist" type="hinge" axis="0 1 0" range="-0.8 0.8"/>
          <inertial pos="0.04 0 0" mass="0.1" diaginertia="0.00005 0.0001 0.0001"/>
          <site name="h1" pos="0.02 0 0.015"/>
          <site name="h2" pos="0.02 0 -0.015"/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <joint name="elbow_follows_wrist" joint1="elbow" joint2="wrist" polycoef="0.1 0.8 0.5 0.2 0"/>
  </equality>
  <tendon>
    <spatial name="m1"><site site="o1"/><site site="u1"/></spatial>
    <spatial name="m2"><site site="o2"/><site site="u2"/></spatial>
    <spatial name="m3"><site site="o3"/><site site="u3"/></spatial>
    <spatial name="m4"><site site="o4"/><site site="u4"/></spatial>
    <spatial name="m5"><site site="o5"/><site site="u1"/></spatial>
    <spatial name="m6"><site site="o6"/><site site="u2"/></spatial>
    <spatial name="m7"><site site="u5"/><site site="h1"/></spatial>
    <spatial name="m8"><site site="u6"/><site site="h2"/></spatial>
  </tendon>
</mujoco>
