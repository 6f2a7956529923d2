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
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.025 0.05" material="floor" pos="2.625 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.025 0.05" material="wall" pos="2.625 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.475 0.05 1.25" material="wall" pos="5.3 1.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="4.55 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.55 0.05 1.25" material="wall" pos="3.8 3.3 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="1.22 0.05 1.25" material="wall" pos="-0.05 2.63 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 0.96 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 0.96 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.63 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="0.305 0.05 1.25" material="wall" pos="-0.05 0.205 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.8835 3.31 0" quat="0 0 0 -1">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.98948 0.43 0.2" pos="0 0 0.2" rgba="0.489 0.227 0.207 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.88948 0.33 0.06" pos="0 0.08 0.46" rgba="0.597 0.276 0.252 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.98948 0.09 0.2" pos="0 -0.34 0.6" rgba="0.489 0.227 0.207 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.93948 0 0.52" rgba="0.489 0.227 0.207 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.93948 0 0.52" rgba="0.489 0.227 0.207 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.8835 2.112 0" quat="0 0 0 -1">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.563 0.318 0.025" pos="0 0 0.395" rgba="0.52 0.359 0.233 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.503 -0.258 0.185" rgba="0.52 0.359 0.233 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.503 0.258 0.185" rgba="0.52 0.359 0.233 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.503 -0.258 0.185" rgba="0.52 0.359 0.233 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.503 0.258 0.185" rgba="0.52 0.359 0.233 1"/>
    </body>
    <body name="TVStand_0" pos="2.2128 0.23 0" quat="1 0 0 0">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.77122 0.22 0.25" pos="0 0 0.25" rgba="0.771 0.697 0.481 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.74122 0.006 0.105" pos="0 0.223 0.125" rgba="0.424 0.285 0.174 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.74122 0.006 0.105" pos="0 0.223 0.375" rgba="0.424 0.285 0.174 1"/>
    </body>
    <body name="ArmChair_0" pos="4.5256 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.43257 0.43 0.2" pos="0 0 0.2" rgba="0.285 0.349 0.488 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.33257 0.33 0.06" pos="0 0.08 0.46" rgba="0.347 0.426 0.595 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.43257 0.09 0.2" pos="0 -0.34 0.6" rgba="0.285 0.349 0.488 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.38257 0 0.52" rgba="0.285 0.349 0.488 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.38257 0 0.52" rgba="0.285 0.349 0.488 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.9251 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.44801 0 0.9" rgba="0.53 0.411 0.244 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.44801 0 0.9" rgba="0.53 0.411 0.244 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.46301 0.01 0.9" pos="0 -0.17 0.9" rgba="0.424 0.329 0.195 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.43301 0.17 0.015" pos="0 0.01 0.04" rgba="0.53 0.411 0.244 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.43301 0.17 0.015" pos="0 0.01 0.5" rgba="0.53 0.411 0.244 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.43301 0.17 0.015" pos="0 0.01 0.95" rgba="0.53 0.411 0.244 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.43301 0.17 0.015" pos="0 0.01 1.4" rgba="0.53 0.411 0.244 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.43301 0.17 0.015" pos="0 0.01 1.78" rgba="0.53 0.411 0.244 1"/>
    </body>
    <body name="SideTable_0" pos="3.67 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.262 0.225 0.025" pos="0 0 0.624" rgba="0.811 0.654 0.483 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2995" pos="-0.232 0 0.2995" rgba="0.811 0.654 0.483 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2995" pos="0.232 0 0.2995" rgba="0.811 0.654 0.483 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.212 0.01 0.06" pos="0 0.195 0.539" rgba="0.789 0.693 0.487 1"/>
    </body>
    <body name="HousePlant_0" pos="0.23 3.4009 0" quat="0.70711 0 0 -0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.925 0.962 0.885 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.178 0.404 0.211 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.178 0.404 0.211 1"/>
    </body>
    <body name="Painting_0" pos="3.75 3.2275 1.3005" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.39705 0.015 0.31823" pos="0 0.015 0.31823" rgba="0.649 0.487 0.357 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.34705 0.003 0.26823" pos="0 0.032 0.31823" rgba="0.364 0.315 0.269 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15617 0.003 0.10729" pos="-0.10412 0.036 0.38187" rgba="0.272 0.669 0.378 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10412 0.003 0.09388" pos="0.12147 0.036 0.25458" rgba="0.843 0.165 0.231 1"/>
    </body>
    <body name="Shelf_0" pos="1.0618 3.75 1.4237" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.401 0.312 0.201 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="5.25 1.03 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.57 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.52 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.61 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="2.705 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.475 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.425 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.515 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.31 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.1335 0.2847 0.4997" quat="0.00397 0 -2e-05 -0.99999">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.48956 0.025 0.28394" pos="0 -0.02 0.42394" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.46956 0.004 0.26394" pos="0 0.007 0.42394" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.4889 0.4553 0.5197" quat="0.29227 2e-05 5e-05 0.95634">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.856 0.841 0.889 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.856 0.841 0.889 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.1357 3.3214 0.5197" quat="0.68949 0 0 -0.72429">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.4194 3.2827 0.5197" quat="0.48579 -1e-05 1e-05 0.87408">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.882 0.224 0.181 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.928 0.786 0.235 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.92 0.536 0.179 1"/>
    </body>
    <body name="Book_0" pos="1.7975 3.3385 0.5197" quat="0.8588 0 0 0.51232">
      <geom name="Book_0_g0" type="box" group="1" size="0.0942 0.1189 0.0208" pos="0 0 0.0208" rgba="0.951 0.741 0.238 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1139 0.0178" pos="0.0947 0 0.0208" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="WateringCan_0" pos="1.6662 2.2954 0.4197" quat="0.79272 -1e-05 1e-05 -0.60959">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.69 0.681 0.76 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.69 0.681 0.76 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.69 0.681 0.76 1"/>
    </body>
    <body name="Plate_0" pos="1.1524 0.1907 1.4147" quat="0.99968 1e-05 -1e-05 0.02547">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.91 0.942 0.904 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.91 0.942 0.904 1"/>
    </body>
    <body name="CreditCard_0" pos="0.6131 0.1971 1.4147" quat="0.96822 0 0 0.2501">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.615 0.312 0.682 1"/>
    </body>
    <body name="Cup_0" pos="2.4003 3.0698 0.5197" quat="0.98938 2e-05 -5e-05 -0.14533">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.892 0.916 0.918 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Watch_0" pos="0.9837 0.1381 0.5147" quat="0.34892 0 0 0.93715">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.658 0.677 0.749 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Candle_0" pos="1.1719 0.1389 0.5147" quat="0.21502 -3e-05 4e-05 -0.97661">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.921 0.807 0.539 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="KeyChain_0" pos="2.8107 0.2134 0.4997" quat="0.84222 0 -1e-05 -0.53914">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Bowl_0" pos="3.686 0.2055 0.6487" quat="0.27684 8e-05 1e-05 0.96092">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.829 0.202 0.218 1"/>
    </body>
    <body name="Newspaper_0" pos="2.1268 2.1391 0.4197" quat="0.93786 0 0 -0.347">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1424 0.2048 0.0044" pos="0 0 0.0044" rgba="0.86 0.831 0.811 1"/>
    </body>
    <body name="RemoteControl_1" pos="0.6724 0.2156 0.5147" quat="0.52429 0 0 0.85154">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_1" pos="2.1626 3.3347 0.5197" quat="0.3524 1e-05 0 -0.93585">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.619 0.271 0.672 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.331 0.69 0.353 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.57 0.338 0.735 1"/>
    </body>
  </worldbody>
</mujoco>
