<mujoco model="living_room_test_07">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.025 0.05" material="floor" pos="2.25 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.025 0.05" material="wall" pos="2.25 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.55 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.505 0.05 1.25" material="wall" pos="-0.05 3.345 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.39 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.39 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.06 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.02 0.05 1.25" material="wall" pos="-0.05 0.92 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="2.1493 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.08308 0.43 0.2" pos="0 0 0.2" rgba="0.558 0.547 0.447 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.98308 0.33 0.06" pos="0 0.08 0.46" rgba="0.681 0.666 0.545 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.08308 0.09 0.2" pos="0 -0.34 0.6" rgba="0.558 0.547 0.447 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.03308 0 0.52" rgba="0.558 0.547 0.447 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.03308 0 0.52" rgba="0.558 0.547 0.447 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.1493 1.585 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.527 0.265 0.025" pos="0 0 0.395" rgba="0.557 0.392 0.2 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.467 -0.205 0.185" rgba="0.557 0.392 0.2 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.467 0.205 0.185" rgba="0.557 0.392 0.2 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.467 -0.205 0.185" rgba="0.557 0.392 0.2 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.467 0.205 0.185" rgba="0.557 0.392 0.2 1"/>
    </body>
    <body name="TVStand_0" pos="3.1408 3.52 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.61889 0.22 0.25" pos="0 0 0.25" rgba="0.772 0.658 0.521 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.58889 0.006 0.105" pos="0 0.223 0.125" rgba="0.691 0.481 0.312 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.58889 0.006 0.105" pos="0 0.223 0.375" rgba="0.691 0.481 0.312 1"/>
    </body>
    <body name="ArmChair_0" pos="1.4946 3.31 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.42741 0.43 0.2" pos="0 0 0.2" rgba="0.295 0.344 0.445 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.32741 0.33 0.06" pos="0 0.08 0.46" rgba="0.36 0.419 0.542 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.42741 0.09 0.2" pos="0 -0.34 0.6" rgba="0.295 0.344 0.445 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.37741 0 0.52" rgba="0.295 0.344 0.445 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.37741 0 0.52" rgba="0.295 0.344 0.445 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="3.8613 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.43307 0 0.9" rgba="0.457 0.298 0.166 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.43307 0 0.9" rgba="0.457 0.298 0.166 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.44807 0.01 0.9" pos="0 -0.17 0.9" rgba="0.366 0.239 0.133 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.41807 0.17 0.015" pos="0 0.01 0.04" rgba="0.457 0.298 0.166 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.41807 0.17 0.015" pos="0 0.01 0.5" rgba="0.457 0.298 0.166 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.41807 0.17 0.015" pos="0 0.01 0.95" rgba="0.457 0.298 0.166 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.41807 0.17 0.015" pos="0 0.01 1.4" rgba="0.457 0.298 0.166 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.41807 0.17 0.015" pos="0 0.01 1.78" rgba="0.457 0.298 0.166 1"/>
    </body>
    <body name="SideTable_0" pos="4.265 1.1818 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.273 0.225 0.025" pos="0 0 0.574" rgba="0.454 0.288 0.154 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2745" pos="-0.243 0 0.2745" rgba="0.454 0.288 0.154 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2745" pos="0.243 0 0.2745" rgba="0.454 0.288 0.154 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.223 0.01 0.06" pos="0 0.195 0.489" rgba="0.673 0.485 0.291 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.35 3.5023 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.893 0.925 0.917 1"/>
    </body>
    <body name="Painting_0" pos="0.9458 0 1.323" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.39487 0.015 0.33237" pos="0 0.015 0.33237" rgba="0.407 0.3 0.172 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.34487 0.003 0.28237" pos="0 0.032 0.33237" rgba="0.495 0.369 0.699 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15519 0.003 0.11295" pos="-0.10346 0.036 0.39884" rgba="0.614 0.296 0.673 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10346 0.003 0.09883" pos="0.1207 0.036 0.2659" rgba="0.857 0.212 0.178 1"/>
    </body>
    <body name="Window_0" pos="3.01 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.68 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.63 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.72 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.74 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.0939 3.4684 0.4997" quat="8e-05 0 -2e-05 -1">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.46664 0.025 0.27065" pos="0 -0.02 0.41065" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.44664 0.004 0.25065" pos="0 0.007 0.41065" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.1049 1.6154 0.4197" quat="0.97941 5e-05 1e-05 0.20188">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.194 0.2 0.176 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.194 0.2 0.176 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.7845 1.5396 0.4197" quat="0.26506 0 0 -0.96423">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.5403 1.7175 0.4197" quat="0.01828 1e-05 0 -0.99983">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.902 0.498 0.177 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.565 0.297 0.706 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.967 0.789 0.231 1"/>
    </body>
    <body name="Box_0" pos="1.5922 0.5346 0.5197" quat="0.99974 0 0 -0.02262">
      <geom name="Box_0_g0" type="box" group="1" size="0.1776 0.11 0.0697" pos="0 0 0.0697" rgba="0.828 0.646 0.448 1"/>
    </body>
    <body name="Statue_0" pos="2.1 0.6042 0.5197" quat="0.75536 0 0 -0.65531">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.294 0.31 0.301 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.294 0.31 0.301 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.294 0.31 0.301 1"/>
    </body>
    <body name="Watch_0" pos="3.9696 0.2223 0.5147" quat="0.99634 0 0 -0.08547">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.68 0.666 0.746 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="3.8668 0.2001 0.0547" quat="0.68396 0 0 0.72952">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.937 0.95 0.929 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.937 0.95 0.929 1"/>
    </body>
    <body name="Bowl_0" pos="1.386 3.3513 0.5197" quat="0.9994 4e-05 -7e-05 0.03464">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.927 0.766 0.189 1"/>
    </body>
    <body name="TissueBox_0" pos="3.6402 0.1722 0.5147" quat="0.97174 0 0 0.23605">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0585" pos="0 0 0.0585" rgba="0.571 0.773 0.867 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.117" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="3.937 0.2524 1.4147" quat="0.61152 1e-05 -2e-05 0.79123">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="WateringCan_0" pos="4.3346 1.2078 0.5987" quat="0.41861 0 2e-05 0.90817">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.813 0.316 0.208 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.813 0.316 0.208 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.813 0.316 0.208 1"/>
    </body>
    <body name="Cup_0" pos="4.1561 0.1858 0.5147" quat="0.47867 0 0 -0.878">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.569 0.325 0.713 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="CellPhone_0" pos="2.0095 0.4071 0.5197" quat="0.99978 0 0 0.02104">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.207 0.219 0.215 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="CreditCard_0" pos="1.2807 3.0292 0.5197" quat="0.96744 0 0 0.25309">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.163 0.543 0.866 1"/>
    </body>
    <body name="Laptop_1" pos="2.7091 0.5708 0.5197" quat="0.80867 4e-05 3e-05 0.58826">
      <geom name="Laptop_1_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.643 0.702 0.721 1"/>
      <geom name="Laptop_1_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_1_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_1_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.643 0.702 0.721 1"/>
      <geom name="Laptop_1_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_1" pos="3.6932 0.2476 1.4147" quat="0.47725 0 0 -0.87877">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_1" pos="2.3156 0.5717 0.5197" quat="0.95307 0 1e-05 0.30276">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.297 0.693 0.377 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.883 0.47 0.13 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.328 0.703 0.371 1"/>
    </body>
  </worldbody>
</mujoco>
