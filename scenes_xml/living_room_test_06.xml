<mujoco model="living_room_test_06">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.9 0.88 0.84 1"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.15 0.05" material="floor" pos="2.875 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.15 0.05" material="wall" pos="2.875 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="5.8 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.925 0.05 1.25" material="wall" pos="4.925 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.55 0.05 1.25" material="wall" pos="4.05 3.55 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="1.335 0.05 1.25" material="wall" pos="-0.05 2.765 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 0.98 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 0.98 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.65 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="0.315 0.05 1.25" material="wall" pos="-0.05 0.215 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="2.0097 3.56 0" quat="0 0 0 -1">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.98948 0.43 0.2" pos="0 0 0.2" rgba="0.489 0.227 0.207 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.88948 0.33 0.06" pos="0 0.08 0.46" rgba="0.597 0.276 0.252 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.98948 0.09 0.2" pos="0 -0.34 0.6" rgba="0.489 0.227 0.207 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.93948 0 0.52" rgba="0.489 0.227 0.207 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.93948 0 0.52" rgba="0.489 0.227 0.207 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.0097 2.362 0" quat="0 0 0 -1">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.563 0.318 0.025" pos="0 0 0.395" rgba="0.52 0.359 0.233 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.503 -0.258 0.185" rgba="0.52 0.359 0.233 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.503 0.258 0.185" rgba="0.52 0.359 0.233 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.503 -0.258 0.185" rgba="0.52 0.359 0.233 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.503 0.258 0.185" rgba="0.52 0.359 0.233 1"/>
    </body>
    <body name="TVStand_0" pos="2.4072 0.23 0" quat="1 0 0 0">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.77122 0.22 0.25" pos="0 0 0.25" rgba="0.771 0.697 0.481 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.74122 0.006 0.105" pos="0 0.223 0.125" rgba="0.424 0.285 0.174 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.74122 0.006 0.105" pos="0 0.223 0.375" rgba="0.424 0.285 0.174 1"/>
    </body>
    <body name="ArmChair_0" pos="3.5425 3.56 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.43257 0.43 0.2" pos="0 0 0.2" rgba="0.285 0.349 0.488 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.33257 0.33 0.06" pos="0 0.08 0.46" rgba="0.347 0.426 0.595 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.43257 0.09 0.2" pos="0 -0.34 0.6" rgba="0.285 0.349 0.488 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.38257 0 0.52" rgba="0.285 0.349 0.488 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.38257 0 0.52" rgba="0.285 0.349 0.488 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.19 2.7883 0" quat="0.70711 0 0 -0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.44082 0 0.9" rgba="0.577 0.345 0.255 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.44082 0 0.9" rgba="0.577 0.345 0.255 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.45582 0.01 0.9" pos="0 -0.17 0.9" rgba="0.462 0.276 0.204 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.42582 0.17 0.015" pos="0 0.01 0.04" rgba="0.577 0.345 0.255 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.42582 0.17 0.015" pos="0 0.01 0.5" rgba="0.577 0.345 0.255 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.42582 0.17 0.015" pos="0 0.01 0.95" rgba="0.577 0.345 0.255 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.42582 0.17 0.015" pos="0 0.01 1.4" rgba="0.577 0.345 0.255 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.42582 0.17 0.015" pos="0 0.01 1.78" rgba="0.577 0.345 0.255 1"/>
    </body>
    <body name="HousePlant_0" pos="0.2468 3.77 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.899 0.938 0.923 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.29 0.544 0.253 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.29 0.544 0.253 1"/>
    </body>
    <body name="Ottoman_0" pos="3.5735 1.6666 0" quat="0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.539 0.262 0.249 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.634 0.309 0.293 1"/>
    </body>
    <body name="Painting_0" pos="4.7822 3 1.4525" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.4698 0.015 0.25926" pos="0 0.015 0.25926" rgba="0.404 0.275 0.202 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.4198 0.003 0.20926" pos="0 0.032 0.25926" rgba="0.266 0.309 0.572 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18891 0.003 0.0837" pos="-0.12594 0.036 0.31111" rgba="0.913 0.748 0.207 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12594 0.003 0.07324" pos="0.14693 0.036 0.20741" rgba="0.617 0.299 0.72 1"/>
    </body>
    <body name="Shelf_0" pos="2.4479 0 1.2268" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.389 0.308 0.171 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.355 4 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.375 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.325 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.415 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="5.75 1.965 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.535 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.485 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.575 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.33 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.2557 0.2427 0.4997" quat="0.99993 2e-05 0 -0.01218">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.53364 0.025 0.30951" pos="0 -0.02 0.44951" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.51364 0.004 0.28951" pos="0 0.007 0.44951" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.2733 2.4405 0.4197" quat="0.03048 0 6e-05 0.99954">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.695 0.69 0.754 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.695 0.69 0.754 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.8489 2.1413 0.4197" quat="0.67064 0 0 -0.74178">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.1679 3.5059 0.5197" quat="0.09422 1e-05 0 -0.99555">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.96 0.769 0.165 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.59 0.335 0.702 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.205 0.527 0.878 1"/>
    </body>
    <body name="Book_0" pos="3.6039 3.5067 0.5197" quat="0.35985 0 0 0.93301">
      <geom name="Book_0_g0" type="box" group="1" size="0.0914 0.1272 0.0108" pos="0 0 0.0108" rgba="0.867 0.507 0.188 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1222 0.0078" pos="0.0919 0 0.0108" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="WateringCan_0" pos="1.2665 3.5915 0.5197" quat="0.68949 -1e-05 2e-05 -0.72429">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.292 0.589 0.32 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.292 0.589 0.32 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.292 0.589 0.32 1"/>
    </body>
    <body name="Cup_0" pos="2.697 3.5878 0.5197" quat="0.98659 0 0 -0.16321">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.974 0.731 0.226 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Candle_0" pos="0.2327 3.0327 0.5147" quat="0.88961 2e-05 -4e-05 -0.45672">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.936 0.829 0.51 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="TissueBox_0" pos="0.2025 2.6558 0.5147" quat="0.14672 0 0 -0.98918">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0559" pos="0 0 0.0559" rgba="0.917 0.959 0.923 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1118" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="2.9505 0.3346 0.4997" quat="0.98095 3e-05 -2e-05 -0.19428">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CellPhone_0" pos="0.1155 2.7574 0.9647" quat="0.14042 0 0 -0.99009">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.172 0.182 0.211 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Watch_0" pos="1.8305 2.5794 0.4197" quat="0.67709 0 0 0.7359">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.656 0.671 0.767 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="0.1956 3.035 0.9647" quat="0.99389 0 0 0.11038">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.911 0.912 0.927 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.911 0.912 0.927 1"/>
    </body>
  </worldbody>
</mujoco>
