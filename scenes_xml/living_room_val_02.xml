<mujoco model="living_room_val_02">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 3.5 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.65 0.05" material="floor" pos="2.625 2.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.65 0.05" material="wall" pos="2.625 2.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.6 0.05 1.25" material="wall" pos="5.3 2.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.885 0.05 1.25" material="wall" pos="3.465 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.13 5.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.13 5.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="0.8 4.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.39 0.05 1.25" material="wall" pos="0.29 5.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.6 0.05 1.25" material="wall" pos="-0.05 2.5 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="4.81 2.7067 0" quat="0.70711 0 0 0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.97968 0.43 0.2" pos="0 0 0.2" rgba="0.353 0.424 0.303 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.87968 0.33 0.06" pos="0 0.08 0.46" rgba="0.431 0.517 0.37 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.97968 0.09 0.2" pos="0 -0.34 0.6" rgba="0.353 0.424 0.303 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.92968 0 0.52" rgba="0.353 0.424 0.303 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.92968 0 0.52" rgba="0.353 0.424 0.303 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.648 2.7067 0" quat="0.70711 0 0 0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.548 0.282 0.025" pos="0 0 0.395" rgba="0.629 0.473 0.343 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.488 -0.222 0.185" rgba="0.629 0.473 0.343 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.488 0.222 0.185" rgba="0.629 0.473 0.343 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.488 -0.222 0.185" rgba="0.629 0.473 0.343 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.488 0.222 0.185" rgba="0.629 0.473 0.343 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 2.8693 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.79211 0.22 0.25" pos="0 0 0.25" rgba="0.765 0.666 0.509 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.76211 0.006 0.105" pos="0 0.223 0.125" rgba="0.547 0.414 0.252 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.76211 0.006 0.105" pos="0 0.223 0.375" rgba="0.547 0.414 0.252 1"/>
    </body>
    <body name="ArmChair_0" pos="3.5667 4.56 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.40926 0.43 0.2" pos="0 0 0.2" rgba="0.42 0.387 0.491 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.30926 0.33 0.06" pos="0 0.08 0.46" rgba="0.513 0.472 0.599 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.40926 0.09 0.2" pos="0 -0.34 0.6" rgba="0.42 0.387 0.491 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.35926 0 0.52" rgba="0.42 0.387 0.491 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.35926 0 0.52" rgba="0.42 0.387 0.491 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.1848 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.902 0.919 0.881 1"/>
    </body>
    <body name="HousePlant_0" pos="5.02 1.4391 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.944 0.953 0.936 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.179 0.462 0.17 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.179 0.462 0.17 1"/>
    </body>
    <body name="Painting_0" pos="3.677 0 1.2178" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.33129 0.015 0.2348" pos="0 0.015 0.2348" rgba="0.762 0.687 0.523 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.28129 0.003 0.1848" pos="0 0.032 0.2348" rgba="0.667 0.209 0.211 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12658 0.003 0.07392" pos="-0.08439 0.036 0.28176" rgba="0.859 0.165 0.183 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08439 0.003 0.06468" pos="0.09845 0.036 0.18784" rgba="0.618 0.279 0.682 1"/>
    </body>
    <body name="Painting_1" pos="2.4821 5 1.2346" quat="0 0 0 -1">
      <geom name="Painting_1_g0" type="box" group="1" size="0.34306 0.015 0.25099" pos="0 0.015 0.25099" rgba="0.554 0.347 0.247 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.29306 0.003 0.20099" pos="0 0.032 0.25099" rgba="0.36 0.452 0.522 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.13188 0.003 0.0804" pos="-0.08792 0.036 0.30119" rgba="0.859 0.219 0.203 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08792 0.003 0.07035" pos="0.10257 0.036 0.20079" rgba="0.577 0.333 0.671 1"/>
    </body>
    <body name="Painting_2" pos="5.25 1.4992 1.3383" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.3696 0.015 0.33618" pos="0 0.015 0.33618" rgba="0.578 0.397 0.229 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.3196 0.003 0.28618" pos="0 0.032 0.33618" rgba="0.705 0.28 0.327 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.14382 0.003 0.11447" pos="-0.09588 0.036 0.40341" rgba="0.31 0.704 0.366 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.09588 0.003 0.10016" pos="0.11186 0.036 0.26894" rgba="0.965 0.749 0.229 1"/>
    </body>
    <body name="Shelf_0" pos="0 2.9885 1.3971" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.411 0.306 0.17 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="5.25 3.495 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.515 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.465 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.555 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.48 5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2275 3.0252 0.5" quat="0.76829 3e-05 2e-05 0.64011">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.47471 0.025 0.27533" pos="0 -0.02 0.41533" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.45471 0.004 0.25533" pos="0 0.007 0.41533" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.7348 3.0346 0.52" quat="0.84156 8e-05 5e-05 0.54016">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.144 0.212 0.166 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.144 0.212 0.166 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.6756 2.3562 0.42" quat="0.57712 0 0 0.81666">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="4.7531 3.4062 0.52" quat="0.90739 -1e-05 2e-05 0.42028">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.317 0.73 0.346 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.961 0.785 0.223 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.169 0.544 0.848 1"/>
    </body>
    <body name="WateringCan_0" pos="3.5859 4.4351 0.52" quat="0.97915 -3e-05 1e-05 -0.20316">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.656 0.704 0.751 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.656 0.704 0.751 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.656 0.704 0.751 1"/>
    </body>
    <body name="Plate_0" pos="4.7932 2.3594 0.52" quat="0.58237 0 0 0.81292">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.69 0.796 0.885 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.69 0.796 0.885 1"/>
    </body>
    <body name="KeyChain_0" pos="3.7328 4.6411 0.52" quat="0.76756 -6e-05 1e-05 -0.64097">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Pillow_0" pos="3.6676 2.8727 0.4198" quat="0.72629 -0.00014 -0.00014 0.68739">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.953 0.967 0.902 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.953 0.967 0.902 1"/>
    </body>
    <body name="Candle_0" pos="4.7515 2.1176 0.52" quat="0.6872 6e-05 3e-05 0.72647">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.95 0.956 0.843 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CreditCard_0" pos="0.1118 2.4307 0.5" quat="0.37006 0 0 0.92901">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.834 0.223 0.204 1"/>
    </body>
    <body name="Cup_0" pos="0.1017 2.1867 0.5" quat="0.98053 0 0 -0.19636">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.925 0.784 0.231 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="RemoteControl_1" pos="4.8882 2.0405 0.52" quat="0.99558 0 0 -0.09394">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_1" pos="4.8739 2.6357 0.52" quat="0.51899 -2e-05 2e-05 0.85478">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.846 0.18 0.172 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.263 0.707 0.379 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.282 0.701 0.324 1"/>
    </body>
  </worldbody>
</mujoco>
