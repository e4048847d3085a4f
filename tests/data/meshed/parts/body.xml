<!-- The body tree and tendons of meshed.xml (this project's own test file, MIT). -->
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <site name="o1" pos="0.04 0 0.05"/>
    <site name="o2" pos="-0.04 0 0.05"/>
    <site name="o3" pos="0 0.04 0.05"/>
    <body name="link" pos="0 0 0.1">
      <joint name="swing" axis="0 1 0"/>
      <inertial pos="0 0 0.1" mass="0.4" diaginertia="0.002 0.002 0.0002"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.2" size="0.015" mass="0"/>
      <geom type="mesh" mesh="cap" pos="0 0 0.2" mass="0"/>
      <site name="i1" pos="0.03 0 0.08"/>
      <site name="i2" pos="-0.03 0 0.08"/>
      <site name="i3" pos="0 0.03 0.08"/>
    </body>
  </worldbody>
  <tendon>
    <spatial name="front"><site site="o1"/><site site="i1"/></spatial>
    <spatial name="back"><site site="o2"/><site site="i2"/></spatial>
    <spatial name="side"><site site="o3"/><site site="i3"/></spatial>
  </tendon>
  <actuator>
    <muscle name="front" tendon="front"/>
    <muscle name="back" tendon="back"/>
    <muscle name="side" tendon="side"/>
  </actuator>
</mujoco>
