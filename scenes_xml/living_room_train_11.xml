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
    <material name="floor" rgba="0.42 0.3 0.22 1"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.15 0.05" material="floor" pos="2.875 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.15 0.05" material="wall" pos="2.875 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.3 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.3 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="3.63 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.05 0.05 1.25" material="wall" pos="4.8 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="5.8 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 1.0247 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.97227 0.43 0.2" pos="0 0 0.2" rgba="0.368 0.394 0.344 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.87227 0.33 0.06" pos="0 0.08 0.46" rgba="0.448 0.481 0.419 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.97227 0.09 0.2" pos="0 -0.34 0.6" rgba="0.368 0.394 0.344 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.92227 0 0.52" rgba="0.368 0.394 0.344 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.92227 0 0.52" rgba="0.368 0.394 0.344 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.595 1.0247 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.533 0.275 0.025" pos="0 0 0.395" rgba="0.663 0.518 0.355 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.473 -0.215 0.185" rgba="0.663 0.518 0.355 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.473 0.215 0.185" rgba="0.663 0.518 0.355 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.473 -0.215 0.185" rgba="0.663 0.518 0.355 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.473 0.215 0.185" rgba="0.663 0.518 0.355 1"/>
    </body>
    <body name="TVStand_0" pos="5.52 0.6634 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.60914 0.22 0.25" pos="0 0 0.25" rgba="0.652 0.478 0.352 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.57914 0.006 0.105" pos="0 0.223 0.125" rgba="0.525 0.366 0.24 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.57914 0.006 0.105" pos="0 0.223 0.375" rgba="0.525 0.366 0.24 1"/>
    </body>
    <body name="ArmChair_0" pos="0.639 3.56 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.43892 0.43 0.2" pos="0 0 0.2" rgba="0.621 0.557 0.466 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.33892 0.33 0.06" pos="0 0.08 0.46" rgba="0.757 0.68 0.568 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.43892 0.09 0.2" pos="0 -0.34 0.6" rgba="0.621 0.557 0.466 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.38892 0 0.52" rgba="0.621 0.557 0.466 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.38892 0 0.52" rgba="0.621 0.557 0.466 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.56 2.1517 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.39642 0 0.9" rgba="0.401 0.275 0.15 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.39642 0 0.9" rgba="0.401 0.275 0.15 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.41142 0.01 0.9" pos="0 -0.17 0.9" rgba="0.321 0.22 0.12 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.38142 0.17 0.015" pos="0 0.01 0.04" rgba="0.401 0.275 0.15 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.38142 0.17 0.015" pos="0 0.01 0.5" rgba="0.401 0.275 0.15 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.38142 0.17 0.015" pos="0 0.01 0.95" rgba="0.401 0.275 0.15 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.38142 0.17 0.015" pos="0 0.01 1.4" rgba="0.401 0.275 0.15 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.38142 0.17 0.015" pos="0 0.01 1.78" rgba="0.401 0.275 0.15 1"/>
    </body>
    <body name="SideTable_0" pos="5.515 2.8231 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.254 0.225 0.025" pos="0 0 0.58" rgba="0.532 0.406 0.222 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2775" pos="-0.224 0 0.2775" rgba="0.532 0.406 0.222 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2775" pos="0.224 0 0.2775" rgba="0.532 0.406 0.222 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.204 0.01 0.06" pos="0 0.195 0.495" rgba="0.549 0.347 0.19 1"/>
    </body>
    <body name="FloorLamp_0" pos="3.0318 3.85 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.966 0.881 0.744 1"/>
    </body>
    <body name="GarbageCan_0" pos="5.58 1.4524 0" quat="0.70711 0 0 0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.955 0.918 0.892 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Desk_0" pos="5.003 3.69 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.534 0.3 0.025" pos="0 0 0.725" rgba="0.454 0.296 0.139 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.504 0 0.35" rgba="0.454 0.296 0.139 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.504 0 0.35" rgba="0.454 0.296 0.139 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.484 0.01 0.06" pos="0 0.27 0.64" rgba="0.819 0.637 0.531 1"/>
    </body>
    <body name="Painting_0" pos="1.2493 0 1.3484" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.39797 0.015 0.22629" pos="0 0.015 0.22629" rgba="0.802 0.737 0.383 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.34797 0.003 0.17629" pos="0 0.032 0.22629" rgba="0.679 0.302 0.328 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15659 0.003 0.07052" pos="-0.10439 0.036 0.27155" rgba="0.967 0.74 0.236 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10439 0.003 0.0617" pos="0.12179 0.036 0.18103" rgba="0.847 0.167 0.217 1"/>
    </body>
    <body name="Painting_1" pos="4.435 0 1.3268" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.39183 0.015 0.34342" pos="0 0.015 0.34342" rgba="0.689 0.523 0.367 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.34183 0.003 0.29342" pos="0 0.032 0.34342" rgba="0.66 0.744 0.528 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.15382 0.003 0.11737" pos="-0.10255 0.036 0.4121" rgba="0.928 0.491 0.122 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.10255 0.003 0.1027" pos="0.11964 0.036 0.27474" rgba="0.581 0.34 0.709 1"/>
    </body>
    <body name="Painting_2" pos="0 3.2953 1.4783" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.31583 0.015 0.25979" pos="0 0.015 0.25979" rgba="0.814 0.69 0.416 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.26583 0.003 0.20979" pos="0 0.032 0.25979" rgba="0.614 0.214 0.318 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.11963 0.003 0.08392" pos="-0.07975 0.036 0.31175" rgba="0.61 0.337 0.673 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.07975 0.003 0.07343" pos="0.09304 0.036 0.20783" rgba="0.613 0.283 0.673 1"/>
    </body>
    <body name="Shelf_0" pos="1.9641 0 1.3412" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.637 0.478 0.335 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="5.75 1.275 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.365 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.315 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.405 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="0 1.93 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.6 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.55 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.64 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.95 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="5.5247 0.6663 0.4997" quat="0.70789 1e-05 -1e-05 -0.70632">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.50601 0.025 0.29348" pos="0 -0.02 0.43348" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.48601 0.004 0.27348" pos="0 0.007 0.43348" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.4721 0.5814 0.5197" quat="0.99108 5e-05 -1e-05 -0.1333">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.686 0.739 0.691 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.686 0.739 0.691 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="5.553 2.2024 0.9647" quat="0.30356 0 0 0.95281">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="5.4895 2.9309 0.6047" quat="0.57202 1e-05 1e-05 -0.82024">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.223 0.561 0.874 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.639 0.33 0.727 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.565 0.302 0.661 1"/>
    </body>
    <body name="CellPhone_0" pos="5.0338 3.5521 0.7497" quat="0.05085 0 0 0.99871">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.947 0.892 0.914 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Newspaper_0" pos="1.5946 0.8023 0.4197" quat="0.22662 0 0 -0.97398">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1594 0.2083 0.0057" pos="0 0 0.0057" rgba="0.878 0.865 0.808 1"/>
    </body>
    <body name="Plate_0" pos="1.5362 1.2508 0.4197" quat="0.93435 -2e-05 0 -0.35636">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.688 0.802 0.88 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.688 0.802 0.88 1"/>
    </body>
    <body name="Watch_0" pos="5.6308 2.3092 0.5147" quat="0.97252 0 0 -0.23281">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.065 0.044 0.083 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="0.43 1.1998 0.5197" quat="0.84143 -3e-05 0 -0.54037">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Box_0" pos="0.4845 0.9268 0.5197" quat="0.08732 0 0 -0.99618">
      <geom name="Box_0_g0" type="box" group="1" size="0.1798 0.1089 0.1192" pos="0 0 0.1192" rgba="0.815 0.664 0.411 1"/>
    </body>
    <body name="CreditCard_0" pos="5.4978 2.3798 0.9647" quat="0.98577 0 0 0.1681">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.164 0.57 0.817 1"/>
    </body>
    <body name="Candle_0" pos="5.5769 2.1343 1.4147" quat="0.1089 0 0 0.99405">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.955 0.913 0.87 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="WateringCan_0" pos="5.3947 3.6115 0.7497" quat="0.14152 0 1e-05 0.98994">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.764 0.286 0.18 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.764 0.286 0.18 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.764 0.286 0.18 1"/>
    </body>
    <body name="Laptop_1" pos="0.5711 1.5648 0.5197" quat="0.40517 2e-05 -5e-05 -0.91424">
      <geom name="Laptop_1_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.153 0.167 0.161 1"/>
      <geom name="Laptop_1_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_1_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_1_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.153 0.167 0.161 1"/>
      <geom name="Laptop_1_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_1" pos="5.5302 2.7672 0.6047" quat="0.66599 0 0 0.74596">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
