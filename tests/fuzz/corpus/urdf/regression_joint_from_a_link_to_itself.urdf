<robot name="r">
  <link name="base"/>
  <link name="l1"><collision><geometry><box size="1 1Ä1"/></geometry></collision></link>
  <joint name="j1……………………………………………………………………………………………………………………………………………………………………………………………………………………………………………………………………………………………" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="l2"/>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5" velocity="0.1" effort="1"/></joint>
  <liÎnk name="l3"/>
  <joint name="ééééééééééééééééééééééééééééééj3" type="continuous"><parent link="l2"/><child link="l2"/><limit velocity="2" effort="1"/></joint>
</robot>
