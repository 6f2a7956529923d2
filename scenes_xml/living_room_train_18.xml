<mujoco model="living_room_train_18">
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
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.425 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 3.325 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.525 0.05" material="floor" pos="2.875 2.375 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.525 0.05" material="wall" pos="2.875 2.375 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.83 0.05 1.25" material="wall" pos="5.8 0.73 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.8 2.01 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.78 2.01 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.735 2.34 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.445 0.05 1.25" material="wall" pos="5.8 2.905 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.925 0.05 1.25" material="wall" pos="4.925 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="4.05 4.05 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 4.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.475 0.05 1.25" material="wall" pos="-0.05 2.375 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 2.7405 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.91234 0.43 0.2" pos="0 0 0.2" rgba="0.262 0.285 0.262 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.81234 0.33 0.06" pos="0 0.08 0.46" rgba="0.32 0.347 0.32 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.91234 0.09 0.2" pos="0 -0.34 0.6" rgba="0.262 0.285 0.262 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.86234 0 0.52" rgba="0.262 0.285 0.262 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.86234 0 0.52" rgba="0.262 0.285 0.262 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.631 2.7405 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.545 0.311 0.025" pos="0 0 0.395" rgba="0.578 0.382 0.215 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.485 -0.251 0.185" rgba="0.578 0.382 0.215 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.485 0.251 0.185" rgba="0.578 0.382 0.215 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.485 -0.251 0.185" rgba="0.578 0.382 0.215 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.485 0.251 0.185" rgba="0.578 0.382 0.215 1"/>
    </body>
    <body name="TVStand_0" pos="5.52 0.7957 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.62363 0.22 0.25" pos="0 0 0.25" rgba="0.657 0.475 0.346 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.59363 0.006 0.105" pos="0 0.223 0.125" rgba="0.756 0.644 0.5 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.59363 0.006 0.105" pos="0 0.223 0.375" rgba="0.756 0.644 0.5 1"/>
    </body>
    <body name="ArmChair_0" pos="2.4832 4.31 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.41999 0.43 0.2" pos="0 0 0.2" rgba="0.374 0.409 0.304 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.31999 0.33 0.06" pos="0 0.08 0.46" rgba="0.457 0.499 0.37 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.41999 0.09 0.2" pos="0 -0.34 0.6" rgba="0.374 0.409 0.304 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.36999 0 0.52" rgba="0.374 0.409 0.304 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.36999 0 0.52" rgba="0.374 0.409 0.304 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="3.81 3.9777 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.40523 0 0.9" rgba="0.446 0.266 0.161 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.40523 0 0.9" rgba="0.446 0.266 0.161 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.42023 0.01 0.9" pos="0 -0.17 0.9" rgba="0.357 0.213 0.129 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.39023 0.17 0.015" pos="0 0.01 0.04" rgba="0.446 0.266 0.161 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.39023 0.17 0.015" pos="0 0.01 0.5" rgba="0.446 0.266 0.161 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.39023 0.17 0.015" pos="0 0.01 0.95" rgba="0.446 0.266 0.161 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.39023 0.17 0.015" pos="0 0.01 1.4" rgba="0.446 0.266 0.161 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.39023 0.17 0.015" pos="0 0.01 1.78" rgba="0.446 0.266 0.161 1"/>
    </body>
    <body name="FloorLamp_0" pos="1.3232 4.6 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.968 0.871 0.805 1"/>
    </body>
    <body name="HousePlant_0" pos="0.5229 0.23 0" quat="1 0 0 0">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.184 0.184 0.166 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.142 0.435 0.283 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.142 0.435 0.283 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 1.4825 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.289 0.447 0.615 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="5.0116 3.25 1.3154" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.32662 0.015 0.2963" pos="0 0.015 0.2963" rgba="0.825 0.7 0.432 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.27662 0.003 0.2463" pos="0 0.032 0.2963" rgba="0.545 0.243 0.289 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12448 0.003 0.09852" pos="-0.08298 0.036 0.35556" rgba="0.848 0.184 0.177 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08298 0.003 0.0862" pos="0.09682 0.036 0.23704" rgba="0.293 0.678 0.348 1"/>
    </body>
    <body name="Painting_1" pos="0.9531 0 1.5212" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.3972 0.015 0.24553" pos="0 0.015 0.24553" rgba="0.585 0.415 0.26 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.3472 0.003 0.19553" pos="0 0.032 0.24553" rgba="0.47 0.573 0.476 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.15624 0.003 0.07821" pos="-0.10416 0.036 0.29463" rgba="0.866 0.472 0.125 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.10416 0.003 0.06843" pos="0.12152 0.036 0.19642" rgba="0.296 0.697 0.347 1"/>
    </body>
    <body name="Painting_2" pos="0 2.7017 1.4792" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.35344 0.015 0.33552" pos="0 0.015 0.33552" rgba="0.815 0.668 0.518 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.30344 0.003 0.28552" pos="0 0.032 0.33552" rgba="0.456 0.456 0.625 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.13655 0.003 0.11421" pos="-0.09103 0.036 0.40262" rgba="0.261 0.713 0.336 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.09103 0.003 0.09993" pos="0.10621 0.036 0.26842" rgba="0.988 0.771 0.185 1"/>
    </body>
    <body name="Window_0" pos="2.865 4.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.555 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.505 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.595 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="4.04 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.51 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.46 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.55 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="5.75 2.66 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="5.4814 0.7496 0.4997" quat="0.68077 1e-05 -1e-05 -0.73249">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.52802 0.025 0.30625" pos="0 -0.02 0.44625" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.50802 0.004 0.28625" pos="0 0.007 0.44625" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.7054 2.8626 0.4197" quat="0.7042 4e-05 -4e-05 -0.71">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.829 0.842 0.873 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.829 0.842 0.873 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.67 2.4275 0.5197" quat="0.99181 0 0 -0.12772">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.5149 4.1344 0.5197" quat="0.97871 1e-05 1e-05 -0.20523">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.93 0.776 0.194 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.318 0.722 0.382 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.306 0.688 0.378 1"/>
    </body>
    <body name="Book_0" pos="3.8331 4.2042 0.5147" quat="0.03371 0 0 0.99943">
      <geom name="Book_0_g0" type="box" group="1" size="0.088 0.1147 0.0104" pos="0 0 0.0104" rgba="0.536 0.416 0.588 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1097 0.0074" pos="0.0885 0 0.0104" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CellPhone_0" pos="3.7789 3.7219 0.5147" quat="0.66798 0 0 0.74418">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.148 0.219 0.223 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Candle_0" pos="1.864 3.1615 0.4197" quat="0.64712 1e-05 -4e-05 -0.76239">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.932 0.941 0.885 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Box_0" pos="3.8025 3.7526 0.9647" quat="0.66216 0 0 -0.74936">
      <geom name="Box_0_g0" type="box" group="1" size="0.1172 0.1284 0.0853" pos="0 0 0.0853" rgba="0.699 0.538 0.367 1"/>
    </body>
    <body name="Cup_0" pos="3.7501 3.6841 0.0547" quat="0.88399 4e-05 -1e-05 0.4675">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.942 0.96 0.927 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Watch_0" pos="3.7898 4.1779 1.4147" quat="0.98626 0 0 0.16518">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.427 0.334 0.174 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="0.5467 2.9752 0.5197" quat="0.98366 0 0 0.18005">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.918 0.936 0.914 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.918 0.936 0.914 1"/>
    </body>
    <body name="WateringCan_0" pos="0.3914 2.2158 0.5197" quat="0.99788 -2e-05 0 0.06504">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.338 0.601 0.356 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.338 0.601 0.356 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.338 0.601 0.356 1"/>
    </body>
    <body name="Statue_0" pos="3.8694 4.067 0.0547" quat="0.74912 0 0 0.66244">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.62 0.43 0.263 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.62 0.43 0.263 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.62 0.43 0.263 1"/>
    </body>
    <body name="Bowl_0" pos="3.7984 4.0399 0.9647" quat="0.95256 5e-05 -6e-05 0.30435">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.869 0.51 0.186 1"/>
    </body>
    <body name="CreditCard_0" pos="3.7238 3.8247 1.4147" quat="0.92884 0 0 -0.37049">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.861 0.529 0.117 1"/>
    </body>
    <body name="Laptop_1" pos="1.5719 2.4183 0.4197" quat="0.71292 4e-05 4e-05 0.70125">
      <geom name="Laptop_1_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.717 0.721 0.753 1"/>
      <geom name="Laptop_1_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_1_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_1_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.717 0.721 0.753 1"/>
      <geom name="Laptop_1_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
  </worldbody>
</mujoco>
