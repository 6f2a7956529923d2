<mujoco model="living_room_train_11">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.8 0.8 0.78 1"/>
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.15 0.05" material="floor" pos="2.25 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.15 0.05" material="wall" pos="2.25 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="4.55 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.925 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.55 0.05 1.25" material="wall" pos="3.3 3.55 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="0.505 0.05 1.25" material="wall" pos="2.845 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel4_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.89 4.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door4_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.89 4.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle4_0" type="box" size="0.06 0.02 0.012" pos="1.56 3.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall4_1" type="box" size="0.77 0.05 1.25" material="wall" pos="0.67 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="2.3988 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.04051 0.43 0.2" pos="0 0 0.2" rgba="0.582 0.567 0.448 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.94051 0.33 0.06" pos="0 0.08 0.46" rgba="0.71 0.691 0.546 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.04051 0.09 0.2" pos="0 -0.34 0.6" rgba="0.582 0.567 0.448 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.99051 0 0.52" rgba="0.582 0.567 0.448 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.99051 0 0.52" rgba="0.582 0.567 0.448 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.3988 1.591 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.568 0.271 0.025" pos="0 0 0.395" rgba="0.562 0.408 0.256 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.508 -0.211 0.185" rgba="0.562 0.408 0.256 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.508 0.211 0.185" rgba="0.562 0.408 0.256 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.508 -0.211 0.185" rgba="0.562 0.408 0.256 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.508 0.211 0.185" rgba="0.562 0.408 0.256 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 3.2332 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.74628 0.22 0.25" pos="0 0 0.25" rgba="0.45 0.297 0.191 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.71628 0.006 0.105" pos="0 0.223 0.125" rgba="0.444 0.256 0.137 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.71628 0.006 0.105" pos="0 0.223 0.375" rgba="0.444 0.256 0.137 1"/>
    </body>
    <body name="ArmChair_0" pos="4.005 2.56 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.4175 0.43 0.2" pos="0 0 0.2" rgba="0.24 0.246 0.293 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.3175 0.33 0.06" pos="0 0.08 0.46" rgba="0.293 0.3 0.357 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.4175 0.09 0.2" pos="0 -0.34 0.6" rgba="0.24 0.246 0.293 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.3675 0 0.52" rgba="0.24 0.246 0.293 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.3675 0 0.52" rgba="0.24 0.246 0.293 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 1.7969 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.273 0.225 0.025" pos="0 0 0.601" rgba="0.388 0.315 0.191 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.288" pos="-0.243 0 0.288" rgba="0.388 0.315 0.191 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.288" pos="0.243 0 0.288" rgba="0.388 0.315 0.191 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.223 0.01 0.06" pos="0 0.195 0.516" rgba="0.656 0.478 0.315 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.8668 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.965 0.9 0.899 1"/>
    </body>
    <body name="HousePlant_0" pos="3.02 3.4356 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.938 0.938 0.881 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.175 0.52 0.234 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.175 0.52 0.234 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.8706 3.83 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.201 0.178 0.202 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3.25 3.6058 1.2998" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.34225 0.015 0.30163" pos="0 0.015 0.30163" rgba="0.398 0.256 0.198 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.29225 0.003 0.25163" pos="0 0.032 0.30163" rgba="0.304 0.34 0.502 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13151 0.003 0.10065" pos="-0.08767 0.036 0.36195" rgba="0.913 0.748 0.18 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08767 0.003 0.08807" pos="0.10229 0.036 0.2413" rgba="0.853 0.185 0.212 1"/>
    </body>
    <body name="Shelf_0" pos="0 3.4008 1.4696" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.689 0.529 0.328 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="0 1.185 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.385 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.335 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.425 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="4.5 1.89 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.7 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.65 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.74 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.24 4 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2334 3.4825 0.4997" quat="0.69867 1e-05 1e-05 0.71545">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.40472 0.025 0.23474" pos="0 -0.02 0.37474" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.38472 0.004 0.21474" pos="0 0.007 0.37474" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.8636 0.5682 0.5197" quat="0.99739 6e-05 0 0.0722">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.655 0.706 0.706 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.655 0.706 0.706 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.3391 0.5266 0.5197" quat="0.43208 0 0 0.90184">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.2628 2.8295 0.4997" quat="0.39537 1e-05 0 -0.91852">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.625 0.271 0.707 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.932 0.771 0.236 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.934 0.725 0.216 1"/>
    </body>
    <body name="Candle_0" pos="2.6211 1.6354 0.4197" quat="0.77546 0 0 0.6314">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.872 0.778 0.496 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Book_0" pos="2.3168 1.5633 0.4197" quat="0.91772 0 0 0.39724">
      <geom name="Book_0_g0" type="box" group="1" size="0.0957 0.1042 0.0197" pos="0 0 0.0197" rgba="0.211 0.549 0.823 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.0992 0.0167" pos="0.0962 0 0.0197" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="2.839 0.5648 0.5197" quat="0.52393 -4e-05 -7e-05 -0.85176">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.93 0.894 0.889 1"/>
    </body>
    <body name="KeyChain_0" pos="0.1624 1.9906 0.6257" quat="0.70853 0 -3e-05 -0.70568">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CellPhone_0" pos="4.095 2.4537 0.5197" quat="0.1944 0 0 0.98092">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.891 0.912 0.905 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="WateringCan_0" pos="0.3203 1.8867 0.6257" quat="0.65611 1e-05 -1e-05 -0.75467">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.797 0.275 0.192 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.797 0.275 0.192 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.797 0.275 0.192 1"/>
    </body>
    <body name="TissueBox_0" pos="3.877 2.3863 0.5197" quat="0.54972 0 0 0.83535">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0571" pos="0 0 0.0571" rgba="0.867 0.817 0.873 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1142" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
