<mujoco model="living_room_train_06">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.025 0.05" material="floor" pos="2.875 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.025 0.05" material="wall" pos="2.875 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="5.8 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.44 0.05 1.25" material="wall" pos="-0.05 3.41 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.52 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.52 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.19 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.085 0.05 1.25" material="wall" pos="-0.05 0.985 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.7399 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.00516 0.43 0.2" pos="0 0 0.2" rgba="0.504 0.251 0.241 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.90516 0.33 0.06" pos="0 0.08 0.46" rgba="0.614 0.306 0.294 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.00516 0.09 0.2" pos="0 -0.34 0.6" rgba="0.504 0.251 0.241 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.95516 0 0.52" rgba="0.504 0.251 0.241 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.95516 0 0.52" rgba="0.504 0.251 0.241 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.7399 1.607 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.504 0.287 0.025" pos="0 0 0.395" rgba="0.521 0.409 0.242 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.444 -0.227 0.185" rgba="0.521 0.409 0.242 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.444 0.227 0.185" rgba="0.521 0.409 0.242 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.444 -0.227 0.185" rgba="0.521 0.409 0.242 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.444 0.227 0.185" rgba="0.521 0.409 0.242 1"/>
    </body>
    <body name="TVStand_0" pos="1.783 3.52 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.77531 0.22 0.25" pos="0 0 0.25" rgba="0.536 0.356 0.256 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.74531 0.006 0.105" pos="0 0.223 0.125" rgba="0.644 0.527 0.37 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.74531 0.006 0.105" pos="0 0.223 0.375" rgba="0.644 0.527 0.37 1"/>
    </body>
    <body name="ArmChair_0" pos="4.1522 3.31 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.47267 0.43 0.2" pos="0 0 0.2" rgba="0.283 0.259 0.311 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.37267 0.33 0.06" pos="0 0.08 0.46" rgba="0.346 0.316 0.379 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.47267 0.09 0.2" pos="0 -0.34 0.6" rgba="0.283 0.259 0.311 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.42267 0 0.52" rgba="0.283 0.259 0.311 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.42267 0 0.52" rgba="0.283 0.259 0.311 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.56 1.9653 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.39049 0 0.9" rgba="0.645 0.495 0.327 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.39049 0 0.9" rgba="0.645 0.495 0.327 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.40549 0.01 0.9" pos="0 -0.17 0.9" rgba="0.516 0.396 0.262 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.37549 0.17 0.015" pos="0 0.01 0.04" rgba="0.645 0.495 0.327 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.37549 0.17 0.015" pos="0 0.01 0.5" rgba="0.645 0.495 0.327 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.37549 0.17 0.015" pos="0 0.01 0.95" rgba="0.645 0.495 0.327 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.37549 0.17 0.015" pos="0 0.01 1.4" rgba="0.645 0.495 0.327 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.37549 0.17 0.015" pos="0 0.01 1.78" rgba="0.645 0.495 0.327 1"/>
    </body>
    <body name="HousePlant_0" pos="5.52 0.2792 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.952 0.919 0.911 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.269 0.516 0.212 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.269 0.516 0.212 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.4516 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.664 0.721 0.763 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Desk_0" pos="4.3056 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.533 0.3 0.025" pos="0 0 0.725" rgba="0.628 0.535 0.329 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.503 0 0.35" rgba="0.628 0.535 0.329 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.503 0 0.35" rgba="0.628 0.535 0.329 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.483 0.01 0.06" pos="0 0.27 0.64" rgba="0.673 0.532 0.336 1"/>
    </body>
    <body name="Painting_0" pos="5.75 0.505 1.3793" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.33152 0.015 0.26289" pos="0 0.015 0.26289" rgba="0.688 0.495 0.323 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.28152 0.003 0.21289" pos="0 0.032 0.26289" rgba="0.668 0.583 0.642 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12668 0.003 0.08515" pos="-0.08446 0.036 0.31546" rgba="0.219 0.533 0.832 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08446 0.003 0.07451" pos="0.09853 0.036 0.21031" rgba="0.844 0.206 0.176 1"/>
    </body>
    <body name="Shelf_0" pos="0 0.7187 1.5436" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.459 0.286 0.194 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.795 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.405 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.355 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.445 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="2.415 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.545 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.495 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.585 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.87 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="1.7065 3.5052 0.4997" quat="0.99907 2e-05 0 -0.04312">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.4625 0.025 0.26825" pos="0 -0.02 0.40825" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.4425 0.004 0.24825" pos="0 0.007 0.40825" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.5234 0.4999 0.5197" quat="0.0198 0 -6e-05 -0.9998">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.7 0.674 0.707 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.7 0.674 0.707 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.9376 1.4374 0.4197" quat="0.12547 0 0 -0.9921">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="4.2836 0.42 0.7497" quat="0.31994 -1e-05 1e-05 0.94744">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.587 0.278 0.723 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.629 0.28 0.735 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.201 0.545 0.876 1"/>
    </body>
    <body name="Book_0" pos="1.1542 0.503 0.5197" quat="0.89354 0 0 0.44898">
      <geom name="Book_0_g0" type="box" group="1" size="0.0911 0.1205 0.0116" pos="0 0 0.0116" rgba="0.878 0.233 0.181 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1155 0.0086" pos="0.0916 0 0.0116" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Cup_0" pos="5.5114 1.9934 0.9647" quat="0.36397 3e-05 3e-05 0.93141">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.158 0.165 0.17 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="TissueBox_0" pos="4.0237 3.2639 0.5197" quat="0.92234 0 0 -0.38637">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0564" pos="0 0 0.0564" rgba="0.878 0.789 0.815 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1128" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="WateringCan_0" pos="5.5191 1.8624 0.0547" quat="0.86303 0 1e-05 0.50516">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.657 0.736 0.763 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.657 0.736 0.763 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.657 0.736 0.763 1"/>
    </body>
    <body name="Plate_0" pos="1.4333 1.5448 0.4197" quat="0.54341 1e-05 -2e-05 0.83947">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.939 0.913 0.905 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.939 0.913 0.905 1"/>
    </body>
    <body name="Statue_0" pos="1.9073 1.6108 0.4197" quat="0.95067 0 0 -0.31021">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.338 0.283 0.332 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.338 0.283 0.332 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.338 0.283 0.332 1"/>
    </body>
    <body name="KeyChain_0" pos="5.5279 1.6811 0.0547" quat="0.99948 2e-05 -1e-05 0.03238">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="RemoteControl_1" pos="2.1241 0.3757 0.5197" quat="0.98838 0 0 0.152">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
