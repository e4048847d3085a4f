<!-- A two-joint arm hanging from a shoulder: ball shoulder, hinge elbow, nine muscles.

     Upper arm 0.30 m, 1.0 kg; forearm 0.25 m, 0.5 kg (solid cylinders). World z is up, the arm
     hangs along -z at the home pose. The elbow flexes about -y, so a positive angle brings the
     forearm forward (+x).
     Muscles, in order:
       sh1 ... sh5  the shoulder's five, laid out like the paper rig's (mirrored below the joint):
                    origins on the torso at radius 0.12 m, 0.03 m above the joint, insertions on
                    the upper arm at radius 0.04 m, 0.10 m below it; sh1 and sh2 are eccentric
                    (they twist the arm about its long axis)
       flexor       elbow flexor (brachialis), upper arm to forearm, in front of the elbow
       extensor     elbow extensor (triceps, short head), upper arm to the olecranon, behind
                    the elbow
       biceps       biarticular: torso in front of the shoulder, via the front of the upper arm,
                    to the forearm
       triceps      biarticular: torso behind the shoulder, via the back of the upper arm, to
                    the olecranon
     Muscle, motor, spring and friction parameters are the reference rig's defaults (plant.rig);
     overrides go into <custom> as msk:NAME (whole rig) or msk:NAME:ELEMENT (one muscle or joint). -->
<mujoco model="arm">
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <geom name="torso" type="box" pos="-0.16 0 0.05" size="0.02 0.15 0.12" contype="0" conaffinity="0" mass="0" rgba="0.6 0.6 0.6 1"/>
    <site name="o_sh1" pos="0.10392 0.06 0.03" size="0.006"/>
    <site name="o_sh2" pos="-0.10392 0.06 0.03" size="0.006"/>
    <site name="o_sh3" pos="0 0.12 0.03" size="0.006"/>
    <site name="o_sh4" pos="-0.10392 -0.06 0.03" size="0.006"/>
    <site name="o_sh5" pos="0.10392 -0.06 0.03" size="0.006"/>
    <site name="o_biceps" pos="0.05 0.0 0.06" size="0.006"/>
    <site name="o_triceps" pos="-0.05 0.0 0.06" size="0.006"/>
    <body name="upper_arm">
      <joint name="shoulder" type="ball"/>
      <inertial pos="0 0 -0.15" mass="1.0" diaginertia="0.0079 0.0079 0.0008"/>
      <geom name="upper_arm" type="cylinder" fromto="0 0 0 0 0 -0.3" size="0.04" contype="0" conaffinity="0" mass="0" rgba="0.8 0.5 0.3 0.6"/>
      <site name="i_sh1" pos="0.006946 0.039392 -0.1" size="0.006"/>
      <site name="i_sh2" pos="-0.006946 0.039392 -0.1" size="0.006"/>
      <site name="i_sh3" pos="0 0.04 -0.1" size="0.006"/>
      <site name="i_sh4" pos="-0.034641 -0.02 -0.1" size="0.006"/>
      <site name="i_sh5" pos="0.034641 -0.02 -0.1" size="0.006"/>
      <site name="o_flexor" pos="0.03 0 -0.15" size="0.006"/>
      <site name="o_extensor" pos="-0.03 0 -0.15" size="0.006"/>
      <site name="v_biceps" pos="0.045 0 -0.12" size="0.006"/>
      <site name="v_triceps" pos="-0.045 0 -0.12" size="0.006"/>
      <body name="forearm" pos="0 0 -0.3">
        <joint name="elbow" type="hinge" axis="0 -1 0"/>
        <inertial pos="0 0 -0.125" mass="0.5" diaginertia="0.002717 0.002717 0.000225"/>
        <geom name="forearm" type="cylinder" fromto="0 0 0 0 0 -0.25" size="0.03" contype="0" conaffinity="0" mass="0" rgba="0.8 0.6 0.4 0.6"/>
        <site name="i_flexor" pos="0.025 0 -0.05" size="0.006"/>
        <site name="i_extensor" pos="-0.03 0 0.02" size="0.006"/>
        <site name="i_biceps" pos="0.025 0 -0.04" size="0.006"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="sh1" width="0.002"><site site="o_sh1"/><site site="i_sh1"/></spatial>
    <spatial name="sh2" width="0.002"><site site="o_sh2"/><site site="i_sh2"/></spatial>
    <spatial name="sh3" width="0.002"><site site="o_sh3"/><site site="i_sh3"/></spatial>
    <spatial name="sh4" width="0.002"><site site="o_sh4"/><site site="i_sh4"/></spatial>
    <spatial name="sh5" width="0.002"><site site="o_sh5"/><site site="i_sh5"/></spatial>
    <spatial name="flexor" width="0.002"><site site="o_flexor"/><site site="i_flexor"/></spatial>
    <spatial name="extensor" width="0.002"><site site="o_extensor"/><site site="i_extensor"/></spatial>
    <spatial name="biceps" width="0.002"><site site="o_biceps"/><site site="v_biceps"/><site site="i_biceps"/></spatial>
    <spatial name="triceps" width="0.002"><site site="o_triceps"/><site site="v_triceps"/><site site="i_extensor"/></spatial>
  </tendon>
</mujoco>
