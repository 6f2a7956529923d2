<mujoco model="living_room_train_10">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.55 0.42 0.3 1"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 3.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.65 0.05" material="floor" pos="2.875 2.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.65 0.05" material="wall" pos="2.875 2.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.485 0.05 1.25" material="wall" pos="5.8 1.385 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.8 3.32 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.78 3.32 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.735 3.65 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.665 0.05 1.25" material="wall" pos="5.8 4.435 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.6 0.05 1.25" material="wall" pos="-0.05 2.5 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="3.2512 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.03093 0.43 0.2" pos="0 0 0.2" rgba="0.241 0.298 0.499 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.93093 0.33 0.06" pos="0 0.08 0.46" rgba="0.294 0.363 0.609 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.03093 0.09 0.2" pos="0 -0.34 0.6" rgba="0.241 0.298 0.499 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.98093 0 0.52" rgba="0.241 0.298 0.499 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.98093 0 0.52" rgba="0.241 0.298 0.499 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.2512 1.584 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.562 0.264 0.025" pos="0 0 0.395" rgba="0.642 0.53 0.331 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.502 -0.204 0.185" rgba="0.642 0.53 0.331 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.502 0.204 0.185" rgba="0.642 0.53 0.331 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.502 -0.204 0.185" rgba="0.642 0.53 0.331 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.502 0.204 0.185" rgba="0.642 0.53 0.331 1"/>
    </body>
    <body name="TVStand_0" pos="3.4259 4.77 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.69014 0.22 0.25" pos="0 0 0.25" rgba="0.516 0.371 0.184 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.66014 0.006 0.105" pos="0 0.223 0.125" rgba="0.524 0.398 0.226 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.66014 0.006 0.105" pos="0 0.223 0.375" rgba="0.524 0.398 0.226 1"/>
    </body>
    <body name="ArmChair_0" pos="4.624 4.56 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.42886 0.43 0.2" pos="0 0 0.2" rgba="0.294 0.272 0.289 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.32886 0.33 0.06" pos="0 0.08 0.46" rgba="0.359 0.332 0.352 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.42886 0.09 0.2" pos="0 -0.34 0.6" rgba="0.294 0.272 0.289 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.37886 0 0.52" rgba="0.294 0.272 0.289 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.37886 0 0.52" rgba="0.294 0.272 0.289 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.56 4.5548 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.40299 0 0.9" rgba="0.637 0.534 0.326 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.40299 0 0.9" rgba="0.637 0.534 0.326 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.41799 0.01 0.9" pos="0 -0.17 0.9" rgba="0.509 0.427 0.261 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.38799 0.17 0.015" pos="0 0.01 0.04" rgba="0.637 0.534 0.326 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.38799 0.17 0.015" pos="0 0.01 0.5" rgba="0.637 0.534 0.326 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.38799 0.17 0.015" pos="0 0.01 0.95" rgba="0.637 0.534 0.326 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.38799 0.17 0.015" pos="0 0.01 1.4" rgba="0.637 0.534 0.326 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.38799 0.17 0.015" pos="0 0.01 1.78" rgba="0.637 0.534 0.326 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 2.5555 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.251 0.225 0.025" pos="0 0 0.569" rgba="0.761 0.683 0.493 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.272" pos="-0.221 0 0.272" rgba="0.761 0.683 0.493 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.272" pos="0.221 0 0.272" rgba="0.761 0.683 0.493 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.201 0.01 0.06" pos="0 0.195 0.484" rgba="0.776 0.66 0.481 1"/>
    </body>
    <body name="FloorLamp_0" pos="5.3915 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.91 0.948 0.91 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.2674 4.83 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.294 0.439 0.597 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0 1.7091 1.3683" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.42742 0.015 0.26422" pos="0 0.015 0.26422" rgba="0.796 0.694 0.371 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.37742 0.003 0.21422" pos="0 0.032 0.26422" rgba="0.686 0.375 0.35 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16984 0.003 0.08569" pos="-0.11323 0.036 0.31706" rgba="0.903 0.501 0.119 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11323 0.003 0.07498" pos="0.1321 0.036 0.21138" rgba="0.883 0.224 0.168 1"/>
    </body>
    <body name="Painting_1" pos="0 3.2465 1.4044" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.38042 0.015 0.25209" pos="0 0.015 0.25209" rgba="0.778 0.636 0.527 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.33042 0.003 0.20209" pos="0 0.032 0.25209" rgba="0.472 0.512 0.538 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.14869 0.003 0.08084" pos="-0.09913 0.036 0.30251" rgba="0.292 0.725 0.315 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.09913 0.003 0.07073" pos="0.11565 0.036 0.20167" rgba="0.864 0.201 0.223 1"/>
    </body>
    <body name="Painting_2" pos="2.7326 5 1.5429" quat="0 0 0 -1">
      <geom name="Painting_2_g0" type="box" group="1" size="0.46591 0.015 0.24684" pos="0 0.015 0.24684" rgba="0.519 0.388 0.258 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.41591 0.003 0.19684" pos="0 0.032 0.24684" rgba="0.77 0.626 0.521 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.18716 0.003 0.07874" pos="-0.12477 0.036 0.29621" rgba="0.333 0.717 0.383 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.12477 0.003 0.06889" pos="0.14557 0.036 0.19747" rgba="0.933 0.474 0.114 1"/>
    </body>
    <body name="Shelf_0" pos="0.6119 5 1.3174" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.658 0.493 0.323 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="3.32 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.7 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.65 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.74 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="5.75 3.97 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.3096 4.747 0.5" quat="0.99842 3e-05 0 -0.05615">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.52766 0.025 0.30605" pos="0 -0.02 0.44605" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.50766 0.004 0.28605" pos="0 0.007 0.44605" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.678 4.4671 0.52" quat="0.21918 2e-05 -9e-05 -0.97568">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.665 0.669 0.703 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.665 0.669 0.703 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.6602 0.6752 0.52" quat="0.64569 0 0 -0.7636">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.0903 0.4848 0.52" quat="0.91137 1e-05 2e-05 -0.4116">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.281 0.699 0.36 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.232 0.553 0.842 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.86 0.536 0.156 1"/>
    </body>
    <body name="Cup_0" pos="0.247 2.7085 0.594" quat="0.77779 -3e-05 -7e-05 0.62852">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.978 0.787 0.232 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Book_0" pos="5.5533 4.6042 0.055" quat="0.58832 0 0 -0.80863">
      <geom name="Book_0_g0" type="box" group="1" size="0.0958 0.1084 0.0114" pos="0 0 0.0114" rgba="0.366 0.408 0.568 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1034 0.0084" pos="0.0963 0 0.0114" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Box_0" pos="2.7284 0.4601 0.52" quat="0.83121 0 0 -0.55595">
      <geom name="Box_0_g0" type="box" group="1" size="0.1222 0.0981 0.0725" pos="0 0 0.0725" rgba="0.739 0.55 0.394 1"/>
    </body>
    <body name="TissueBox_0" pos="5.5495 4.5917 1.415" quat="0.36875 0 0 0.92953">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0564" pos="0 0 0.0564" rgba="0.913 0.77 0.868 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1128" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="0.3481 2.5029 0.594" quat="0.91262 0 0 -0.4088">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.143 0.19 0.229 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="CreditCard_0" pos="5.5937 4.5007 0.965" quat="0.9611 0 0 -0.2762">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.308 0.732 0.387 1"/>
    </body>
    <body name="Statue_0" pos="0.6113 4.948 1.3474" quat="0.70478 2e-05 1e-05 0.70942">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.819 0.834 0.76 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.819 0.834 0.76 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.819 0.834 0.76 1"/>
    </body>
    <body name="WateringCan_0" pos="3.3813 1.6125 0.42" quat="0.9595 3e-05 1e-05 -0.28172">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.823 0.287 0.181 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.823 0.287 0.181 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.823 0.287 0.181 1"/>
    </body>
    <body name="Candle_0" pos="3.1277 1.55 0.42" quat="0.99604 0 0 0.08886">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.862 0.822 0.529 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
  </worldbody>
</mujoco>
