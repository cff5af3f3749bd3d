<?xml version="1.0"?>
<robot name="arm">
  <link name="base">
    <visual>
     <?xml ve <geometry><box size="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="tip"?>
</robot>
