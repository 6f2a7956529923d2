<mujoco model="living_room_val_01">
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
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.4 0.05" material="floor" pos="2.625 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.4 0.05" material="wall" pos="2.625 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.59 0.05 1.25" material="wall" pos="5.3 0.49 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.3 1.53 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.28 1.53 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.235 1.86 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.56 0.05 1.25" material="wall" pos="5.3 2.54 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="4.55 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.8 3.8 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 1.2158 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.08428 0.43 0.2" pos="0 0 0.2" rgba="0.29 0.272 0.311 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.98428 0.33 0.06" pos="0 0.08 0.46" rgba="0.354 0.332 0.38 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.08428 0.09 0.2" pos="0 -0.34 0.6" rgba="0.29 0.272 0.311 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.03428 0 0.52" rgba="0.29 0.272 0.311 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.03428 0 0.52" rgba="0.29 0.272 0.311 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.595 1.2158 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.498 0.275 0.025" pos="0 0 0.395" rgba="0.409 0.316 0.146 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.438 -0.215 0.185" rgba="0.409 0.316 0.146 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.438 0.215 0.185" rgba="0.409 0.316 0.146 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.438 -0.215 0.185" rgba="0.409 0.316 0.146 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.438 0.215 0.185" rgba="0.409 0.316 0.146 1"/>
    </body>
    <body name="TVStand_0" pos="3.52 3.7782 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.70952 0.22 0.25" pos="0 0 0.25" rgba="0.531 0.398 0.253 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.67952 0.006 0.105" pos="0 0.223 0.125" rgba="0.382 0.296 0.138 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.67952 0.006 0.105" pos="0 0.223 0.375" rgba="0.382 0.296 0.138 1"/>
    </body>
    <body name="ArmChair_0" pos="4.6199 2.56 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.46834 0.43 0.2" pos="0 0 0.2" rgba="0.608 0.573 0.45 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.36834 0.33 0.06" pos="0 0.08 0.46" rgba="0.741 0.699 0.548 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.46834 0.09 0.2" pos="0 -0.34 0.6" rgba="0.608 0.573 0.45 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.41834 0 0.52" rgba="0.608 0.573 0.45 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.41834 0 0.52" rgba="0.608 0.573 0.45 1"/>
    </body>
    <body name="SideTable_0" pos="2.2181 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.246 0.225 0.025" pos="0 0 0.605" rgba="0.401 0.272 0.162 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.29" pos="-0.216 0 0.29" rgba="0.401 0.272 0.162 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.29" pos="0.216 0 0.29" rgba="0.401 0.272 0.162 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.196 0.01 0.06" pos="0 0.195 0.52" rgba="0.515 0.413 0.252 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.0726 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.949 0.936 0.803 1"/>
    </body>
    <body name="HousePlant_0" pos="0.23 3.6871 0" quat="0.70711 0 0 -0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.201 0.214 0.203 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.184 0.385 0.252 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.184 0.385 0.252 1"/>
    </body>
    <body name="Ottoman_0" pos="2.8283 1.8564 0" quat="-0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.342 0.453 0.346 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.403 0.533 0.407 1"/>
    </body>
    <body name="Painting_0" pos="4.3803 3 1.2798" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.33424 0.015 0.31017" pos="0 0.015 0.31017" rgba="0.772 0.74 0.371 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.28424 0.003 0.26017" pos="0 0.032 0.31017" rgba="0.546 0.314 0.206 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12791 0.003 0.10407" pos="-0.08527 0.036 0.3722" rgba="0.926 0.737 0.226 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08527 0.003 0.09106" pos="0.09948 0.036 0.24814" rgba="0.227 0.515 0.827 1"/>
    </body>
    <body name="Painting_1" pos="1.1375 0 1.4465" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.33446 0.015 0.24231" pos="0 0.015 0.24231" rgba="0.776 0.693 0.486 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.28446 0.003 0.19231" pos="0 0.032 0.24231" rgba="0.741 0.644 0.61 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.12801 0.003 0.07692" pos="-0.08534 0.036 0.29077" rgba="0.178 0.582 0.819 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08534 0.003 0.06731" pos="0.09956 0.036 0.19385" rgba="0.883 0.532 0.139 1"/>
    </body>
    <body name="Painting_2" pos="2.2437 0 1.5414" quat="1 0 0 0">
      <geom name="Painting_2_g0" type="box" group="1" size="0.33295 0.015 0.28465" pos="0 0.015 0.28465" rgba="0.085 0.129 0.075 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.28295 0.003 0.23465" pos="0 0.032 0.28465" rgba="0.6 0.216 0.182 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.12733 0.003 0.09386" pos="-0.08488 0.036 0.34158" rgba="0.328 0.662 0.345 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.08488 0.003 0.08213" pos="0.09903 0.036 0.22772" rgba="0.972 0.747 0.167 1"/>
    </body>
    <body name="Shelf_0" pos="3.75 3.6391 1.4081" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.672 0.483 0.33 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.22 4.5 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.53 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.48 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.57 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="5.25 2.18 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.5211 3.699 0.5" quat="0.74298 3e-05 2e-05 0.66931">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.4231 0.025 0.2454" pos="0 -0.02 0.3854" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.4031 0.004 0.2254" pos="0 0.007 0.3854" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.6701 2.4727 0.52" quat="0.93698 9e-05 -3e-05 -0.34939">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.148 0.183 0.236 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.148 0.183 0.236 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.6247 1.0466 0.52" quat="0.90075 0 0 0.43434">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.6199 1.326 0.52" quat="0.36617 3e-05 1e-05 -0.93055">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.631 0.292 0.698 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.884 0.475 0.19 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.58 0.321 0.694 1"/>
    </body>
    <body name="Box_0" pos="1.6513 0.9297 0.42" quat="0.16441 0 0 0.98639">
      <geom name="Box_0_g0" type="box" group="1" size="0.1373 0.0979 0.0642" pos="0 0 0.0642" rgba="0.82 0.621 0.472 1"/>
    </body>
    <body name="CellPhone_0" pos="3.4918 4.2904 0.5" quat="0.86852 0 0 -0.49566">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.083 0.091 0.049 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="CreditCard_0" pos="0.3651 1.7849 0.52" quat="0.99856 0 0 -0.05356">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.905 0.486 0.158 1"/>
    </body>
    <body name="Plate_0" pos="0.5307 0.6134 0.52" quat="0.37486 0 0 -0.92708">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.694 0.788 0.909 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.694 0.788 0.909 1"/>
    </body>
    <body name="Watch_0" pos="2.194 0.2292 0.63" quat="0.96581 0 0 0.25926">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.688 0.709 0.718 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="WateringCan_0" pos="1.5472 1.5044 0.42" quat="0.99346 -1e-05 -1e-05 0.11421">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.787 0.266 0.232 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.787 0.266 0.232 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.787 0.266 0.232 1"/>
    </body>
    <body name="Cup_0" pos="2.9054 1.9833 0.44" quat="0.99781 -9e-05 -3e-05 -0.06617">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.302 0.704 0.321 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="KeyChain_0" pos="0.6493 1.6958 0.52" quat="0.89 -3e-05 -2e-05 -0.45595">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
  </worldbody>
</mujoco>
