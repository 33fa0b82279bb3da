<!-- Bad input: an include of a file that does not exist. See mjcf_missing_include.xml.expect. -->
<mujoco model="include">
  <include file="no_such_part.xml"/>
  <worldbody/>
</mujoco>
