<mujoco model="living_room_test_09">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.4 0.05" material="floor" pos="2.625 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.4 0.05" material="wall" pos="2.625 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="5.3 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.69 0.05 1.25" material="wall" pos="3.66 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.52 4.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.52 4.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.19 4.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.585 0.05 1.25" material="wall" pos="0.485 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="4.81 2.072 0" quat="0.70711 0 0 0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.03344 0.43 0.2" pos="0 0 0.2" rgba="0.275 0.309 0.499 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.93344 0.33 0.06" pos="0 0.08 0.46" rgba="0.335 0.376 0.608 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.03344 0.09 0.2" pos="0 -0.34 0.6" rgba="0.275 0.309 0.499 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.98344 0 0.52" rgba="0.275 0.309 0.499 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.98344 0 0.52" rgba="0.275 0.309 0.499 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.639 2.072 0" quat="0.70711 0 0 0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.453 0.291 0.025" pos="0 0 0.395" rgba="0.757 0.632 0.487 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.393 -0.231 0.185" rgba="0.757 0.632 0.487 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.393 0.231 0.185" rgba="0.757 0.632 0.487 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.393 -0.231 0.185" rgba="0.757 0.632 0.487 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.393 0.231 0.185" rgba="0.757 0.632 0.487 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 2.4494 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.60439 0.22 0.25" pos="0 0 0.25" rgba="0.792 0.636 0.476 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.57439 0.006 0.105" pos="0 0.223 0.125" rgba="0.439 0.316 0.187 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.57439 0.006 0.105" pos="0 0.223 0.375" rgba="0.439 0.316 0.187 1"/>
    </body>
    <body name="ArmChair_0" pos="4.81 3.7082 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44513 0.43 0.2" pos="0 0 0.2" rgba="0.486 0.271 0.2 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34513 0.33 0.06" pos="0 0.08 0.46" rgba="0.593 0.331 0.244 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44513 0.09 0.2" pos="0 -0.34 0.6" rgba="0.486 0.271 0.2 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39513 0 0.52" rgba="0.486 0.271 0.2 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39513 0 0.52" rgba="0.486 0.271 0.2 1"/>
    </body>
    <body name="SideTable_0" pos="2.7649 4.265 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.227 0.225 0.025" pos="0 0 0.54" rgba="0.395 0.307 0.177 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2575" pos="-0.197 0 0.2575" rgba="0.395 0.307 0.177 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2575" pos="0.197 0 0.2575" rgba="0.395 0.307 0.177 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.177 0.01 0.06" pos="0 0.195 0.455" rgba="0.434 0.315 0.159 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.1472 4.35 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.953 0.893 0.894 1"/>
    </body>
    <body name="Painting_0" pos="4.5396 0 1.3761" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.44171 0.015 0.30432" pos="0 0.015 0.30432" rgba="0.807 0.679 0.364 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.39171 0.003 0.25432" pos="0 0.032 0.30432" rgba="0.273 0.408 0.674 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17627 0.003 0.10173" pos="-0.11751 0.036 0.36518" rgba="0.326 0.688 0.385 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11751 0.003 0.08901" pos="0.1371 0.036 0.24345" rgba="0.933 0.489 0.117 1"/>
    </body>
    <body name="Painting_1" pos="0 4.0612 1.453" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.32812 0.015 0.22685" pos="0 0.015 0.22685" rgba="0.642 0.517 0.334 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.27812 0.003 0.17685" pos="0 0.032 0.22685" rgba="0.517 0.464 0.355 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.12516 0.003 0.07074" pos="-0.08344 0.036 0.27222" rgba="0.622 0.273 0.679 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08344 0.003 0.0619" pos="0.09734 0.036 0.18148" rgba="0.817 0.162 0.239 1"/>
    </body>
    <body name="Painting_2" pos="5.25 1.9758 1.3155" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.31839 0.015 0.25919" pos="0 0.015 0.25919" rgba="0.791 0.665 0.461 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.26839 0.003 0.20919" pos="0 0.032 0.25919" rgba="0.359 0.306 0.621 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.12078 0.003 0.08367" pos="-0.08052 0.036 0.31102" rgba="0.635 0.304 0.676 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.08052 0.003 0.07322" pos="0.09394 0.036 0.20735" rgba="0.885 0.222 0.212 1"/>
    </body>
    <body name="Shelf_0" pos="2.5703 4.5 1.5443" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.388 0.252 0.171 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.465 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.575 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.525 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.615 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="0 2.545 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.625 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.575 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.665 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.87 4.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2786 2.5662 0.5" quat="0.68939 2e-05 -3e-05 -0.72439">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.44306 0.025 0.25698" pos="0 -0.02 0.39698" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.42306 0.004 0.23698" pos="0 0.007 0.39698" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="4.7662 2.1116 0.52" quat="0.67297 6e-05 -7e-05 -0.73967">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.206 0.159 0.229 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.206 0.159 0.229 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="3.6182 2.1364 0.42" quat="0.26517 0 0 0.9642">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="4.5995 2.4905 0.52" quat="0.87111 -1e-05 2e-05 0.49109">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.889 0.536 0.164 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.571 0.281 0.695 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.29 0.732 0.335 1"/>
    </body>
    <body name="Box_0" pos="2.7554 4.2602 0.565" quat="0.28795 0 0 -0.95764">
      <geom name="Box_0_g0" type="box" group="1" size="0.1335 0.1378 0.1137" pos="0 0 0.1137" rgba="0.81 0.662 0.445 1"/>
    </body>
    <body name="Statue_0" pos="3.8427 2.2299 0.42" quat="0.05827 0 0 0.9983">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.812 0.839 0.751 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.812 0.839 0.751 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.812 0.839 0.751 1"/>
    </body>
    <body name="Plate_0" pos="4.7389 3.7629 0.52" quat="0.4977 2e-05 2e-05 0.86735">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.685 0.794 0.896 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.685 0.794 0.896 1"/>
    </body>
    <body name="CreditCard_0" pos="4.9136 2.4235 0.52" quat="0.18604 0 0 0.98254">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.305 0.716 0.368 1"/>
    </body>
    <body name="Book_0" pos="4.7242 1.4112 0.52" quat="0.44321 1e-05 0 -0.89642">
      <geom name="Book_0_g0" type="box" group="1" size="0.09 0.121 0.0236" pos="0 0 0.0236" rgba="0.898 0.486 0.152 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.116 0.0206" pos="0.0905 0 0.0236" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CellPhone_0" pos="2.1879 4.4638 1.5743" quat="0.70649 0 0 -0.70772">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.107 0.072 0.106 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="KeyChain_0" pos="3.6638 1.787 0.42" quat="0.37567 -4e-05 0 -0.92675">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="WateringCan_0" pos="4.5955 2.756 0.52" quat="0.99507 -3e-05 3e-05 0.09922">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.692 0.665 0.693 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.692 0.665 0.693 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.692 0.665 0.693 1"/>
    </body>
    <body name="Bowl_0" pos="4.853 1.7676 0.52" quat="0.99636 7e-05 -0.00012 0.0853">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.937 0.918 0.943 1"/>
    </body>
    <body name="RemoteControl_1" pos="2.534 4.4563 1.5743" quat="0.77998 0 0 0.6258">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
