<!-- A rig split over an include, with a mesh: the import must resolve both (this project's own test file, MIT). -->
<mujoco model="meshed">
  <compiler meshdir="meshes" angle="degree"/>
  <asset>
    <mesh name="cap" file="cap.obj" scale="0.02 0.02 0.02"/>
  </asset>
  <default>
    <joint type="hinge" damping="0.05" armature="0.002" range="-60 60"/>
  </default>
  <include file="parts/body.xml"/>
</mujoco>
