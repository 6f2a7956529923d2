<mujoco model="living_room_train_13">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.65 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.85 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.9 2.275 0.05" material="floor" pos="2.75 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.9 2.275 0.05" material="wall" pos="2.75 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.225 0.05 1.25" material="wall" pos="5.55 2.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.545 0.05 1.25" material="wall" pos="5.055 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.06 4.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.06 4.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="3.73 4.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.855 0.05 1.25" material="wall" pos="1.755 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.9652 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.9939 0.43 0.2" pos="0 0 0.2" rgba="0.419 0.379 0.499 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.8939 0.33 0.06" pos="0 0.08 0.46" rgba="0.511 0.463 0.608 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.9939 0.09 0.2" pos="0 -0.34 0.6" rgba="0.419 0.379 0.499 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.9439 0 0.52" rgba="0.419 0.379 0.499 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.9439 0 0.52" rgba="0.419 0.379 0.499 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.9652 1.629 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.549 0.309 0.025" pos="0 0 0.395" rgba="0.623 0.516 0.359 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.489 -0.249 0.185" rgba="0.623 0.516 0.359 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.489 0.249 0.185" rgba="0.623 0.516 0.359 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.489 -0.249 0.185" rgba="0.623 0.516 0.359 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.489 0.249 0.185" rgba="0.623 0.516 0.359 1"/>
    </body>
    <body name="TVStand_0" pos="2.3951 4.02 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.60978 0.22 0.25" pos="0 0 0.25" rgba="0.664 0.501 0.33 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.57978 0.006 0.105" pos="0 0.223 0.125" rgba="0.556 0.392 0.25 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.57978 0.006 0.105" pos="0 0.223 0.375" rgba="0.556 0.392 0.25 1"/>
    </body>
    <body name="ArmChair_0" pos="3.4287 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.46702 0.43 0.2" pos="0 0 0.2" rgba="0.242 0.288 0.28 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.36702 0.33 0.06" pos="0 0.08 0.46" rgba="0.295 0.351 0.341 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.46702 0.09 0.2" pos="0 -0.34 0.6" rgba="0.242 0.288 0.28 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.41702 0 0.52" rgba="0.242 0.288 0.28 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.41702 0 0.52" rgba="0.242 0.288 0.28 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.31 3.5161 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.42968 0 0.9" rgba="0.434 0.269 0.155 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.42968 0 0.9" rgba="0.434 0.269 0.155 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.44468 0.01 0.9" pos="0 -0.17 0.9" rgba="0.347 0.216 0.124 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.41468 0.17 0.015" pos="0 0.01 0.04" rgba="0.434 0.269 0.155 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.41468 0.17 0.015" pos="0 0.01 0.5" rgba="0.434 0.269 0.155 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.41468 0.17 0.015" pos="0 0.01 0.95" rgba="0.434 0.269 0.155 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.41468 0.17 0.015" pos="0 0.01 1.4" rgba="0.434 0.269 0.155 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.41468 0.17 0.015" pos="0 0.01 1.78" rgba="0.434 0.269 0.155 1"/>
    </body>
    <body name="SideTable_0" pos="5.265 0.3575 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.27 0.225 0.025" pos="0 0 0.552" rgba="0.633 0.505 0.348 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2635" pos="-0.24 0 0.2635" rgba="0.633 0.505 0.348 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2635" pos="0.24 0 0.2635" rgba="0.633 0.505 0.348 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.22 0.01 0.06" pos="0 0.195 0.467" rgba="0.82 0.693 0.464 1"/>
    </body>
    <body name="FloorLamp_0" pos="5.35 2.2433 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.948 0.897 0.787 1"/>
    </body>
    <body name="Desk_0" pos="0.31 3.6538 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.522 0.3 0.025" pos="0 0 0.725" rgba="0.64 0.503 0.324 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.492 0 0.35" rgba="0.64 0.503 0.324 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.492 0 0.35" rgba="0.64 0.503 0.324 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.472 0.01 0.06" pos="0 0.27 0.64" rgba="0.432 0.288 0.156 1"/>
    </body>
    <body name="Painting_0" pos="4.2378 0 1.2057" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.41547 0.015 0.32435" pos="0 0.015 0.32435" rgba="0.432 0.248 0.154 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.36547 0.003 0.27435" pos="0 0.032 0.32435" rgba="0.329 0.428 0.64 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16446 0.003 0.10974" pos="-0.10964 0.036 0.38922" rgba="0.562 0.312 0.677 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10964 0.003 0.09602" pos="0.12791 0.036 0.25948" rgba="0.204 0.564 0.849 1"/>
    </body>
    <body name="Shelf_0" pos="0 3.2821 1.5207" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.764 0.689 0.519 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="3.255 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.445 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.395 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.485 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="0 1.765 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.405 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.355 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.445 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.41 4.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.2649 4.0432 0.4997" quat="0.01105 0 -2e-05 -0.99994">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.4388 0.025 0.2545" pos="0 -0.02 0.3945" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.4188 0.004 0.2345" pos="0 0.007 0.3945" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.2762 1.6493 0.4197" quat="0.33662 2e-05 -5e-05 -0.94164">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.214 0.156 0.204 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.214 0.156 0.204 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="5.2523 3.8268 0.9647" quat="0.81198 0 0 0.58369">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.4056 3.6024 0.7497" quat="0.09654 1e-05 0 -0.99533">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.597 0.261 0.665 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.987 0.727 0.18 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.852 0.181 0.23 1"/>
    </body>
    <body name="CellPhone_0" pos="5.3768 3.8079 0.0547" quat="0.99999 0 0 -0.0032">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.066 0.104 0.094 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Book_0" pos="3.5455 0.5489 0.5197" quat="0.99082 0 0 0.13516">
      <geom name="Book_0_g0" type="box" group="1" size="0.0915 0.1098 0.0119" pos="0 0 0.0119" rgba="0.875 0.501 0.126 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1048 0.0089" pos="0.092 0 0.0119" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Statue_0" pos="5.2603 3.5794 0.5147" quat="0.49 0 0 0.87172">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.89 0.808 0.775 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.89 0.808 0.775 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.89 0.808 0.775 1"/>
    </body>
    <body name="Watch_0" pos="5.3212 3.2445 0.0547" quat="0.91271 0 0 -0.40861">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.444 0.283 0.228 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Cup_0" pos="3.2948 0.5656 0.5197" quat="0.03728 -1e-05 4e-05 -0.9993">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.965 0.903 0.916 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="TissueBox_0" pos="1.8678 1.5558 0.4197" quat="0.83513 0 0 -0.55005">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0565" pos="0 0 0.0565" rgba="0.587 0.729 0.87 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.113" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="5.1997 3.5801 1.4147" quat="0.9766 1e-05 -1e-05 -0.21507">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="WateringCan_0" pos="1.7274 0.5362 0.5197" quat="0.59134 1e-05 3e-05 -0.80642">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.29 0.575 0.336 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.29 0.575 0.336 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.29 0.575 0.336 1"/>
    </body>
    <body name="RemoteControl_1" pos="5.3304 3.4079 0.5147" quat="0.9902 0 0 0.13964">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
