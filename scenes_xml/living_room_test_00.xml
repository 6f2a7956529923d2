<mujoco model="living_room_test_00">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.42 0.3 0.22 1"/>
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.15 0.05" material="floor" pos="2.25 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.15 0.05" material="wall" pos="2.25 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.475 0.05 1.25" material="wall" pos="4.55 1.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.8 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.05 3.425 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="0.395 0.05 1.25" material="wall" pos="-0.05 3.705 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.86 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.86 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.53 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="1.255 0.05 1.25" material="wall" pos="-0.05 1.155 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="2.7903 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.9701 0.43 0.2" pos="0 0 0.2" rgba="0.58 0.567 0.431 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.8701 0.33 0.06" pos="0 0.08 0.46" rgba="0.707 0.691 0.525 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.9701 0.09 0.2" pos="0 -0.34 0.6" rgba="0.58 0.567 0.431 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.9201 0 0.52" rgba="0.58 0.567 0.431 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.9201 0 0.52" rgba="0.58 0.567 0.431 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.7903 1.581 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.466 0.261 0.025" pos="0 0 0.395" rgba="0.694 0.518 0.327 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.406 -0.201 0.185" rgba="0.694 0.518 0.327 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.406 0.201 0.185" rgba="0.694 0.518 0.327 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.406 -0.201 0.185" rgba="0.694 0.518 0.327 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.406 0.201 0.185" rgba="0.694 0.518 0.327 1"/>
    </body>
    <body name="TVStand_0" pos="1.1463 3.77 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.60187 0.22 0.25" pos="0 0 0.25" rgba="0.541 0.361 0.226 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.57187 0.006 0.105" pos="0 0.223 0.125" rgba="0.423 0.288 0.194 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.57187 0.006 0.105" pos="0 0.223 0.375" rgba="0.423 0.288 0.194 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 0.547 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44106 0.43 0.2" pos="0 0 0.2" rgba="0.275 0.299 0.488 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34106 0.33 0.06" pos="0 0.08 0.46" rgba="0.335 0.365 0.595 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44106 0.09 0.2" pos="0 -0.34 0.6" rgba="0.275 0.299 0.488 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39106 0 0.52" rgba="0.275 0.299 0.488 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39106 0 0.52" rgba="0.275 0.299 0.488 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.19 1.4931 0" quat="0.70711 0 0 -0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.45746 0 0.9" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.45746 0 0.9" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.47246 0.01 0.9" pos="0 -0.17 0.9" rgba="0.537 0.399 0.242 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 0.04" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 0.5" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 0.95" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 1.4" rgba="0.671 0.499 0.302 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.44246 0.17 0.015" pos="0 0.01 1.78" rgba="0.671 0.499 0.302 1"/>
    </body>
    <body name="SideTable_0" pos="4.265 0.4269 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.227 0.225 0.025" pos="0 0 0.548" rgba="0.674 0.488 0.349 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2615" pos="-0.197 0 0.2615" rgba="0.674 0.488 0.349 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2615" pos="0.197 0 0.2615" rgba="0.674 0.488 0.349 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.177 0.01 0.06" pos="0 0.195 0.463" rgba="0.759 0.625 0.526 1"/>
    </body>
    <body name="HousePlant_0" pos="4.27 0.9296 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.737 0.381 0.246 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.119 0.395 0.252 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.119 0.395 0.252 1"/>
    </body>
    <body name="GarbageCan_0" pos="4.0611 2.58 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.677 0.707 0.741 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3 3.3785 1.3238" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.40165 0.015 0.29798" pos="0 0.015 0.29798" rgba="0.061 0.093 0.082 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.35165 0.003 0.24798" pos="0 0.032 0.29798" rgba="0.385 0.334 0.518 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15824 0.003 0.09919" pos="-0.10549 0.036 0.35758" rgba="0.861 0.465 0.126 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10549 0.003 0.08679" pos="0.12308 0.036 0.23839" rgba="0.838 0.207 0.199 1"/>
    </body>
    <body name="Window_0" pos="3.2 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.49 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.44 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.53 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="4.5 1.755 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.425 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.375 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.465 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 2.21 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="1.159 3.7674 0.4997" quat="0.99674 2e-05 0 0.08065">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.5497 0.025 0.31883" pos="0 -0.02 0.45883" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.5297 0.004 0.29883" pos="0 0.007 0.45883" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.6641 1.6036 0.4197" quat="0.87288 5e-05 3e-05 0.48793">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.16 0.197 0.18 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.16 0.197 0.18 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.2297 1.2024 0.9647" quat="0.81675 0 0 0.57699">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="4.2348 0.3666 0.5727" quat="0.38572 -1e-05 1e-05 0.92262">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.973 0.717 0.233 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.291 0.688 0.347 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.179 0.529 0.863 1"/>
    </body>
    <body name="Cup_0" pos="0.5979 0.393 0.5197" quat="0.42196 -1e-05 -5e-05 0.90662">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.977 0.746 0.191 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Watch_0" pos="0.2341 1.8631 0.0547" quat="0.57951 0 0 -0.81497">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.471 0.335 0.178 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Candle_0" pos="0.156 1.5083 0.0547" quat="0.13988 0 0 -0.99017">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.895 0.793 0.539 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Newspaper_0" pos="3.313 0.5095 0.5197" quat="0.90813 0 0 0.41868">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1455 0.2117 0.0046" pos="0 0 0.0046" rgba="0.89 0.847 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="2.6348 0.5575 0.5197" quat="0.43235 -5e-05 -6e-05 -0.90171">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.224 0.532 0.883 1"/>
    </body>
    <body name="Statue_0" pos="0.495 0.731 0.5197" quat="0.94151 0 0 -0.33699">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.311 0.3 0.328 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.311 0.3 0.328 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.311 0.3 0.328 1"/>
    </body>
    <body name="CreditCard_0" pos="2.3649 0.5246 0.5197" quat="0.20985 0 0 0.97773">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.93 0.788 0.231 1"/>
    </body>
    <body name="Book_0" pos="0.1938 1.4969 1.4147" quat="0.70131 0 0 0.71286">
      <geom name="Book_0_g0" type="box" group="1" size="0.0844 0.124 0.0247" pos="0 0 0.0247" rgba="0.427 0.531 0.402 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.119 0.0217" pos="0.0849 0 0.0247" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TissueBox_0" pos="0.1843 1.4605 0.9647" quat="0.9322 0 0 -0.36194">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.053" pos="0 0 0.053" rgba="0.897 0.955 0.909 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.106" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="2.268 0.4129 0.5197" quat="0.74356 0 0 -0.66867">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.099 0.059 0.066 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
