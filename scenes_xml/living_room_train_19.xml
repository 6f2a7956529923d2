<mujoco model="living_room_train_19">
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
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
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
    <geom name="shell_wall1_0" type="box" size="1.725 0.05 1.25" material="wall" pos="5.3 1.625 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.05 0.05 1.25" material="wall" pos="4.3 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.3 3.925 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.725 0.05 1.25" material="wall" pos="1.625 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="1.45 0.05 1.25" material="wall" pos="-0.05 3.15 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.25 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.25 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.92 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="0.45 0.05 1.25" material="wall" pos="-0.05 0.35 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="4.0108 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.01835 0.43 0.2" pos="0 0 0.2" rgba="0.601 0.547 0.433 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.91835 0.33 0.06" pos="0 0.08 0.46" rgba="0.733 0.668 0.529 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.01835 0.09 0.2" pos="0 -0.34 0.6" rgba="0.601 0.547 0.433 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.96835 0 0.52" rgba="0.601 0.547 0.433 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.96835 0 0.52" rgba="0.601 0.547 0.433 1"/>
    </body>
    <body name="CoffeeTable_0" pos="4.0108 1.588 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.481 0.268 0.025" pos="0 0 0.395" rgba="0.579 0.414 0.185 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.421 -0.208 0.185" rgba="0.579 0.414 0.185 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.421 0.208 0.185" rgba="0.579 0.414 0.185 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.421 -0.208 0.185" rgba="0.579 0.414 0.185 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.421 0.208 0.185" rgba="0.579 0.414 0.185 1"/>
    </body>
    <body name="TVStand_0" pos="1.7116 4.27 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.61488 0.22 0.25" pos="0 0 0.25" rgba="0.513 0.397 0.2 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.58488 0.006 0.105" pos="0 0.223 0.125" rgba="0.808 0.684 0.54 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.58488 0.006 0.105" pos="0 0.223 0.375" rgba="0.808 0.684 0.54 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 3.9532 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.47386 0.43 0.2" pos="0 0 0.2" rgba="0.254 0.288 0.272 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.37386 0.33 0.06" pos="0 0.08 0.46" rgba="0.31 0.351 0.332 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.47386 0.09 0.2" pos="0 -0.34 0.6" rgba="0.254 0.288 0.272 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.42386 0 0.52" rgba="0.254 0.288 0.272 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.42386 0 0.52" rgba="0.254 0.288 0.272 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.06 2.2479 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.42646 0 0.9" rgba="0.446 0.272 0.189 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.42646 0 0.9" rgba="0.446 0.272 0.189 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.44146 0.01 0.9" pos="0 -0.17 0.9" rgba="0.357 0.217 0.152 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.41146 0.17 0.015" pos="0 0.01 0.04" rgba="0.446 0.272 0.189 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.41146 0.17 0.015" pos="0 0.01 0.5" rgba="0.446 0.272 0.189 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.41146 0.17 0.015" pos="0 0.01 0.95" rgba="0.446 0.272 0.189 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.41146 0.17 0.015" pos="0 0.01 1.4" rgba="0.446 0.272 0.189 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.41146 0.17 0.015" pos="0 0.01 1.78" rgba="0.446 0.272 0.189 1"/>
    </body>
    <body name="FloorLamp_0" pos="1.744 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.918 0.864 0.814 1"/>
    </body>
    <body name="HousePlant_0" pos="0.23 0.2776 0" quat="0.70711 0 0 -0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.176 0.154 0.239 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.169 0.485 0.185 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.169 0.485 0.185 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.08 4.1498 0" quat="0.70711 0 0 0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.949 0.915 0.896 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Ottoman_0" pos="3.3147 2.8095 0" quat="0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.267 0.351 0.464 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.314 0.413 0.546 1"/>
    </body>
    <body name="Painting_0" pos="5.25 1.3253 1.4907" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.42644 0.015 0.23948" pos="0 0.015 0.23948" rgba="0.79 0.675 0.537 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.37644 0.003 0.18948" pos="0 0.032 0.23948" rgba="0.381 0.411 0.331 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.1694 0.003 0.07579" pos="-0.11293 0.036 0.28738" rgba="0.876 0.532 0.14 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11293 0.003 0.06632" pos="0.13175 0.036 0.19159" rgba="0.987 0.724 0.174 1"/>
    </body>
    <body name="Painting_1" pos="3.25 3.8607 1.3179" quat="0.70711 0 0 0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.48599 0.015 0.24582" pos="0 0.015 0.24582" rgba="0.576 0.369 0.233 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.43599 0.003 0.19582" pos="0 0.032 0.24582" rgba="0.556 0.297 0.349 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.19619 0.003 0.07833" pos="-0.1308 0.036 0.29498" rgba="0.812 0.192 0.216 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.1308 0.003 0.06854" pos="0.1526 0.036 0.19666" rgba="0.856 0.212 0.204 1"/>
    </body>
    <body name="Painting_2" pos="4.0292 0 1.4857" quat="1 0 0 0">
      <geom name="Painting_2_g0" type="box" group="1" size="0.49386 0.015 0.27044" pos="0 0.015 0.27044" rgba="0.11 0.098 0.069 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.44386 0.003 0.22044" pos="0 0.032 0.27044" rgba="0.396 0.534 0.382 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.19974 0.003 0.08817" pos="-0.13316 0.036 0.32452" rgba="0.897 0.527 0.178 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.13316 0.003 0.07715" pos="0.15535 0.036 0.21635" rgba="0.832 0.178 0.205 1"/>
    </body>
    <body name="Window_0" pos="4.14 3.25 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.43 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.38 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.47 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.6 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="1.6766 4.2539 0.4997" quat="0.99813 2e-05 0 0.06106">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.49879 0.025 0.2893" pos="0 -0.02 0.4293" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.47879 0.004 0.2693" pos="0 0.007 0.4293" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.246 1.557 0.4197" quat="0.12216 1e-05 -5e-05 -0.99251">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.84 0.865 0.892 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.84 0.865 0.892 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.8365 1.6423 0.4197" quat="0.05487 0 0 -0.99849">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="3.2338 2.8932 0.4397" quat="0.04048 -1e-05 0 0.99918">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.894 0.941 0.933 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.937 0.475 0.132 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.825 0.164 0.208 1"/>
    </body>
    <body name="Cup_0" pos="0.5567 4.2018 0.5197" quat="0.87698 0 0 -0.48052">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.237 0.515 0.863 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Plate_0" pos="4.668 0.6294 0.5197" quat="0.99965 2e-05 -1e-05 -0.02661">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.916 0.914 0.898 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.916 0.914 0.898 1"/>
    </body>
    <body name="Newspaper_0" pos="3.9359 0.5317 0.5197" quat="0.99956 0 0 0.02972">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1411 0.2131 0.0045" pos="0 0 0.0045" rgba="0.87 0.854 0.786 1"/>
    </body>
    <body name="KeyChain_0" pos="5.1371 2.5893 0.5147" quat="0.85824 -3e-05 0 -0.51324">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Book_0" pos="5.056 2.426 0.0547" quat="0.80337 0 0 0.59548">
      <geom name="Book_0_g0" type="box" group="1" size="0.0866 0.113 0.0174" pos="0 0 0.0174" rgba="0.758 0.654 0.552 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.108 0.0144" pos="0.0871 0 0.0174" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="0.4031 4.0392 0.5197" quat="0.74233 -2e-05 -7e-05 -0.67003">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.952 0.762 0.199 1"/>
    </body>
    <body name="WateringCan_0" pos="5.0212 2.3613 1.4147" quat="0.86626 1e-05 2e-05 0.49959">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.793 0.287 0.22 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.793 0.287 0.22 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.793 0.287 0.22 1"/>
    </body>
    <body name="Candle_0" pos="4.9552 1.9484 0.0547" quat="0.32534 -3e-05 -4e-05 -0.9456">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.886 0.792 0.474 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Box_0" pos="3.4618 0.4849 0.5197" quat="0.19905 0 0 0.97999">
      <geom name="Box_0_g0" type="box" group="1" size="0.1192 0.1127 0.095" pos="0 0 0.095" rgba="0.821 0.683 0.428 1"/>
    </body>
    <body name="Watch_0" pos="4.3775 0.6422 0.5197" quat="0.99881 0 0 0.04875">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.463 0.261 0.198 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Statue_0" pos="0.684 3.9036 0.5197" quat="0.75874 0 0 0.65139">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.586 0.419 0.265 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.586 0.419 0.265 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.586 0.419 0.265 1"/>
    </body>
    <body name="CreditCard_0" pos="5.0022 2.0982 0.5147" quat="0.35077 0 0 0.93646">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.858 0.232 0.204 1"/>
    </body>
    <body name="RemoteControl_1" pos="4.9753 2.2891 0.5147" quat="0.03838 0 0 -0.99926">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
