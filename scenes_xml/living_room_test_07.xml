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
    <material name="floor" rgba="0.42 0.3 0.22 1"/>
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.275 0.05" material="floor" pos="2.25 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.275 0.05" material="wall" pos="2.25 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="4.55 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.8 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.05 3.675 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="1.41 0.05 1.25" material="wall" pos="-0.05 2.94 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.08 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.08 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.75 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="0.365 0.05 1.25" material="wall" pos="-0.05 0.265 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="4.06 1.7991 0" quat="0.70711 0 0 0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.95115 0.43 0.2" pos="0 0 0.2" rgba="0.271 0.317 0.467 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.85115 0.33 0.06" pos="0 0.08 0.46" rgba="0.33 0.386 0.569 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.95115 0.09 0.2" pos="0 -0.34 0.6" rgba="0.271 0.317 0.467 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.90115 0 0.52" rgba="0.271 0.317 0.467 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.90115 0 0.52" rgba="0.271 0.317 0.467 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.878 1.7991 0" quat="0.70711 0 0 0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.595 0.302 0.025" pos="0 0 0.395" rgba="0.457 0.293 0.172 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.535 -0.242 0.185" rgba="0.457 0.293 0.172 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.535 0.242 0.185" rgba="0.457 0.293 0.172 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.535 -0.242 0.185" rgba="0.457 0.293 0.172 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.535 0.242 0.185" rgba="0.457 0.293 0.172 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 2.9506 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.64411 0.22 0.25" pos="0 0 0.25" rgba="0.384 0.294 0.191 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.61411 0.006 0.105" pos="0 0.223 0.125" rgba="0.746 0.665 0.507 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.61411 0.006 0.105" pos="0 0.223 0.375" rgba="0.746 0.665 0.507 1"/>
    </body>
    <body name="ArmChair_0" pos="1.7952 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44968 0.43 0.2" pos="0 0 0.2" rgba="0.257 0.344 0.485 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34968 0.33 0.06" pos="0 0.08 0.46" rgba="0.314 0.42 0.592 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44968 0.09 0.2" pos="0 -0.34 0.6" rgba="0.257 0.344 0.485 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39968 0 0.52" rgba="0.257 0.344 0.485 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39968 0 0.52" rgba="0.257 0.344 0.485 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="3.5307 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.45636 0 0.9" rgba="0.761 0.678 0.508 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.45636 0 0.9" rgba="0.761 0.678 0.508 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.47136 0.01 0.9" pos="0 -0.17 0.9" rgba="0.609 0.542 0.406 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.44136 0.17 0.015" pos="0 0.01 0.04" rgba="0.761 0.678 0.508 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.44136 0.17 0.015" pos="0 0.01 0.5" rgba="0.761 0.678 0.508 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.44136 0.17 0.015" pos="0 0.01 0.95" rgba="0.761 0.678 0.508 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.44136 0.17 0.015" pos="0 0.01 1.4" rgba="0.761 0.678 0.508 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.44136 0.17 0.015" pos="0 0.01 1.78" rgba="0.761 0.678 0.508 1"/>
    </body>
    <body name="SideTable_0" pos="1.6076 4.015 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.249 0.225 0.025" pos="0 0 0.588" rgba="0.657 0.532 0.334 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2815" pos="-0.219 0 0.2815" rgba="0.657 0.532 0.334 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2815" pos="0.219 0 0.2815" rgba="0.657 0.532 0.334 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.199 0.01 0.06" pos="0 0.195 0.503" rgba="0.793 0.629 0.529 1"/>
    </body>
    <body name="HousePlant_0" pos="2.77 3.8831 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.201 0.154 0.175 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.232 0.522 0.208 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.232 0.522 0.208 1"/>
    </body>
    <body name="GarbageCan_0" pos="4.33 0.543 0" quat="0.70711 0 0 0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.279 0.437 0.609 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Ottoman_0" pos="1.3754 2.8683 0" quat="-0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.401 0.472 0.322 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.471 0.555 0.379 1"/>
    </body>
    <body name="Painting_0" pos="0.8389 4.25 1.499" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.41985 0.015 0.23091" pos="0 0.015 0.23091" rgba="0.691 0.477 0.337 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.36985 0.003 0.18091" pos="0 0.032 0.23091" rgba="0.264 0.462 0.496 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16643 0.003 0.07237" pos="-0.11096 0.036 0.2771" rgba="0.824 0.166 0.217 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11096 0.003 0.06332" pos="0.12945 0.036 0.18473" rgba="0.299 0.686 0.322 1"/>
    </body>
    <body name="Window_0" pos="4.5 1.185 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.535 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.485 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.575 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="1.965 4.25 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.545 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.495 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.585 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.43 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2011 3.0754 0.4997" quat="0.72184 1e-05 -1e-05 -0.69206">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.47689 0.025 0.2766" pos="0 -0.02 0.4166" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.45689 0.004 0.2566" pos="0 0.007 0.4166" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.625 3.9757 0.6127" quat="0.13552 1e-05 -5e-05 -0.99077">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.817 0.886 0.863 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.817 0.886 0.863 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.8134 1.4207 0.4197" quat="0.52526 0 0 0.85094">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.0437 1.4081 0.4197" quat="0.58596 1e-05 1e-05 -0.81034">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.284 0.522 0.561 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.572 0.275 0.704 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.283 0.711 0.324 1"/>
    </body>
    <body name="Watch_0" pos="3.8626 1.2833 0.5197" quat="0.06576 0 0 -0.99784">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.47 0.261 0.209 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="3.8463 1.9909 0.5197" quat="0.47215 0 0 -0.88152">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.205 0.184 0.17 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Book_0" pos="3.0142 2.202 0.4197" quat="0.40073 1e-05 0 -0.9162">
      <geom name="Book_0_g0" type="box" group="1" size="0.0733 0.1024 0.0231" pos="0 0 0.0231" rgba="0.166 0.562 0.856 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.0974 0.0201" pos="0.0738 0 0.0231" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Box_0" pos="2.792 1.7921 0.4197" quat="0.61487 0 0 0.78863">
      <geom name="Box_0_g0" type="box" group="1" size="0.1157 0.1373 0.0939" pos="0 0 0.0939" rgba="0.756 0.537 0.383 1"/>
    </body>
    <body name="TissueBox_0" pos="3.3642 0.2611 0.9647" quat="0.00496 0 0 -0.99999">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.053" pos="0 0 0.053" rgba="0.899 0.95 0.898 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.106" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="3.8803 1.5967 0.5197" quat="0.78051 0 0 0.62514">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.931 0.936 0.924 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.931 0.936 0.924 1"/>
    </body>
    <body name="WateringCan_0" pos="1.8504 0.5131 0.5197" quat="0.59379 1e-05 3e-05 -0.80462">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.693 0.666 0.702 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.693 0.666 0.702 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.693 0.666 0.702 1"/>
    </body>
    <body name="KeyChain_0" pos="1.4264 2.9537 0.4397" quat="0.32489 -2e-05 1e-05 -0.94575">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Laptop_1" pos="3.9433 2.3756 0.5197" quat="0.08056 0 6e-05 0.99675">
      <geom name="Laptop_1_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.17 0.161 0.2 1"/>
      <geom name="Laptop_1_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_1_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_1_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.17 0.161 0.2 1"/>
      <geom name="Laptop_1_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
  </worldbody>
</mujoco>
