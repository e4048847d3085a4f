<mujoco model="tendon-muscle-finger">
<!-- =================================================
	Copyright 2020 Vikash Kumar
	Model	:: tendon-finger (MuJoCoV2.0)
	Author	:: Vikash Kumar (vikashplus@gmail.com)
	source	:: https://github.com/vikashplus
	License	:: Under Apache License, Version 2.0 (the "License"); you may not use this file except in compliance with the License. You may obtain a copy of the License at http://www.apache.org/licenses/LICENSE-2.0 Unless required by applicable law or agreed to in writing, software distributed under the License is distributed on an "AS IS" BASIS, WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied. See the License for the specific language governing permissions and limitations under the License.
====================================================== -->
	<include file="finger_v0.xml"/>
	<actuator>
		<muscle name="extn" tendon="extn" class="muscle" lmin="0.5" fvmax="1" fpmax="50" ctrlrange="0 1"/>
		<muscle name="adabR" tendon="adabR" class="muscle" lmin="0.5" fvmax="1" fpmax="50" ctrlrange="0 1"/>
		<muscle name="adabL" tendon="adabL" class="muscle" lmin="0.5" fvmax="1" fpmax="50" ctrlrange="0 1"/>
		<muscle name="mflx" tendon="mflx" class="muscle" lmin="0.5" fvmax="1" fpmax="50" ctrlrange="0 1"/>
		<muscle name="dflx" tendon="dflx" class="muscle" lmin="0.5" fvmax="1" fpmax="50" ctrlrange="0 1"/>
	</actuator>
</mujoco>