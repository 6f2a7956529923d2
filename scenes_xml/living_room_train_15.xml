<mujoco model="living_room_train_15">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.62 0.55 0.45 1"/>
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.65 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.85 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.9 2.025 0.05" material="floor" pos="2.75 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.9 2.025 0.05" material="wall" pos="2.75 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.225 0.05 1.25" material="wall" pos="5.55 1.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="4.8 2.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="4.05 3.05 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="0.65 0.05 1.25" material="wall" pos="-0.05 3.2 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.1 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.1 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.77 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="0.875 0.05 1.25" material="wall" pos="-0.05 0.775 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="2.2728 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.02044 0.43 0.2" pos="0 0 0.2" rgba="0.28 0.26 0.276 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.92044 0.33 0.06" pos="0 0.08 0.46" rgba="0.342 0.317 0.337 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.02044 0.09 0.2" pos="0 -0.34 0.6" rgba="0.28 0.26 0.276 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.97044 0 0.52" rgba="0.28 0.26 0.276 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.97044 0 0.52" rgba="0.28 0.26 0.276 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.2728 1.617 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.514 0.297 0.025" pos="0 0 0.395" rgba="0.569 0.361 0.24 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.454 -0.237 0.185" rgba="0.569 0.361 0.24 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.454 0.237 0.185" rgba="0.569 0.361 0.24 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.454 -0.237 0.185" rgba="0.569 0.361 0.24 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.454 0.237 0.185" rgba="0.569 0.361 0.24 1"/>
    </body>
    <body name="TVStand_0" pos="4.7708 2.02 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.63859 0.22 0.25" pos="0 0 0.25" rgba="0.757 0.635 0.495 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.60859 0.006 0.105" pos="0 0.223 0.125" rgba="0.672 0.504 0.302 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.60859 0.006 0.105" pos="0 0.223 0.375" rgba="0.672 0.504 0.302 1"/>
    </body>
    <body name="ArmChair_0" pos="3.56 2.8418 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.40591 0.43 0.2" pos="0 0 0.2" rgba="0.354 0.394 0.31 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.30591 0.33 0.06" pos="0 0.08 0.46" rgba="0.432 0.481 0.378 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.40591 0.09 0.2" pos="0 -0.34 0.6" rgba="0.354 0.394 0.31 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.35591 0 0.52" rgba="0.354 0.394 0.31 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.35591 0 0.52" rgba="0.354 0.394 0.31 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.19 3.2108 0" quat="0.70711 0 0 -0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.45426 0 0.9" rgba="0.653 0.53 0.37 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.45426 0 0.9" rgba="0.653 0.53 0.37 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.46926 0.01 0.9" pos="0 -0.17 0.9" rgba="0.522 0.424 0.296 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.43926 0.17 0.015" pos="0 0.01 0.04" rgba="0.653 0.53 0.37 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.43926 0.17 0.015" pos="0 0.01 0.5" rgba="0.653 0.53 0.37 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.43926 0.17 0.015" pos="0 0.01 0.95" rgba="0.653 0.53 0.37 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.43926 0.17 0.015" pos="0 0.01 1.4" rgba="0.653 0.53 0.37 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.43926 0.17 0.015" pos="0 0.01 1.78" rgba="0.653 0.53 0.37 1"/>
    </body>
    <body name="SideTable_0" pos="4.4527 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.26 0.225 0.025" pos="0 0 0.554" rgba="0.772 0.679 0.513 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2645" pos="-0.23 0 0.2645" rgba="0.772 0.679 0.513 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2645" pos="0.23 0 0.2645" rgba="0.772 0.679 0.513 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.21 0.01 0.06" pos="0 0.195 0.469" rgba="0.803 0.683 0.529 1"/>
    </body>
    <body name="FloorLamp_0" pos="1.0212 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.91 0.867 0.749 1"/>
    </body>
    <body name="Ottoman_0" pos="1.3027 2.7185 0" quat="0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.542 0.261 0.232 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.637 0.307 0.272 1"/>
    </body>
    <body name="Painting_0" pos="4.9261 2.25 1.5143" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.43435 0.015 0.24853" pos="0 0.015 0.24853" rgba="0.653 0.485 0.326 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.38435 0.003 0.19853" pos="0 0.032 0.24853" rgba="0.756 0.583 0.488 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17296 0.003 0.07941" pos="-0.1153 0.036 0.29823" rgba="0.228 0.541 0.874 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.1153 0.003 0.06949" pos="0.13452 0.036 0.19882" rgba="0.281 0.726 0.372 1"/>
    </body>
    <body name="Painting_1" pos="4.9094 0 1.2649" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.4472 0.015 0.23977" pos="0 0.015 0.23977" rgba="0.519 0.403 0.247 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.3972 0.003 0.18977" pos="0 0.032 0.23977" rgba="0.716 0.589 0.621 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.17874 0.003 0.07591" pos="-0.11916 0.036 0.28772" rgba="0.869 0.514 0.148 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.11916 0.003 0.06642" pos="0.13902 0.036 0.19181" rgba="0.273 0.732 0.345 1"/>
    </body>
    <body name="Window_0" pos="1.755 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.485 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.435 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.525 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="5.5 1.095 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.555 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.505 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.595 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.45 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="4.6911 2.0643 0.4997" quat="0.01192 0 -2e-05 -0.99993">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.51133 0.025 0.29657" pos="0 -0.02 0.43657" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.49133 0.004 0.27657" pos="0 0.007 0.43657" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.2453 0.5094 0.5197" quat="0.33277 2e-05 5e-05 0.94301">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.662 0.738 0.749 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.662 0.738 0.749 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.2702 2.9619 0.5147" quat="0.06371 0 0 0.99797">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.5762 2.9899 0.5197" quat="0.79407 1e-05 1e-05 -0.60783">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.854 0.174 0.213 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.909 0.521 0.12 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.574 0.32 0.701 1"/>
    </body>
    <body name="CreditCard_0" pos="3.4147 2.8571 0.5197" quat="0.99594 0 0 -0.09005">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.971 0.735 0.212 1"/>
    </body>
    <body name="Pillow_0" pos="2.332 1.6253 0.4197" quat="0.10117 1e-05 -1e-05 0.99487">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.41 0.47 0.388 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.41 0.47 0.388 1"/>
    </body>
    <body name="Cup_0" pos="0.2911 2.8819 1.4147" quat="0.99354 2e-05 -5e-05 0.11346">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.912 0.511 0.17 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Book_0" pos="0.1898 3.0135 0.0547" quat="0.06093 0 0 0.99814">
      <geom name="Book_0_g0" type="box" group="1" size="0.0908 0.1292 0.0159" pos="0 0 0.0159" rgba="0.324 0.434 0.577 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1242 0.0129" pos="0.0913 0 0.0159" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="2.9572 0.5049 0.5197" quat="0.54901 8e-05 -1e-05 0.83581">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.919 0.757 0.236 1"/>
    </body>
    <body name="Newspaper_0" pos="1.3016 2.709 0.4397" quat="0.04432 0 0 -0.99902">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1592 0.2033 0.0054" pos="0 0 0.0054" rgba="0.847 0.885 0.852 1"/>
    </body>
    <body name="Statue_0" pos="5.3063 2.1106 0.4997" quat="0.99964 0 0 -0.02681">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.875 0.865 0.741 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.875 0.865 0.741 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.875 0.865 0.741 1"/>
    </body>
    <body name="CellPhone_0" pos="0.2331 3.4156 0.9647" quat="0.37484 0 0 -0.92709">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.923 0.969 0.946 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
