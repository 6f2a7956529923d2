<mujoco model="living_room_train_02">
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
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.65 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.85 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.9 2.275 0.05" material="floor" pos="2.75 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.9 2.275 0.05" material="wall" pos="2.75 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.85 0.05 1.25" material="wall" pos="2.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.455 0.05 1.25" material="wall" pos="5.55 0.355 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.55 1.26 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.53 1.26 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.485 1.59 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.445 0.05 1.25" material="wall" pos="5.55 2.155 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="4.8 2.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.925 0.05 1.25" material="wall" pos="4.05 3.425 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 2.2995 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.99931 0.43 0.2" pos="0 0 0.2" rgba="0.487 0.251 0.207 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.89931 0.33 0.06" pos="0 0.08 0.46" rgba="0.594 0.306 0.253 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.99931 0.09 0.2" pos="0 -0.34 0.6" rgba="0.487 0.251 0.207 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.94931 0 0.52" rgba="0.487 0.251 0.207 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.94931 0 0.52" rgba="0.487 0.251 0.207 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.626 2.2995 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.466 0.306 0.025" pos="0 0 0.395" rgba="0.78 0.646 0.491 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.406 -0.246 0.185" rgba="0.78 0.646 0.491 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.406 0.246 0.185" rgba="0.78 0.646 0.491 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.406 -0.246 0.185" rgba="0.78 0.646 0.491 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.406 0.246 0.185" rgba="0.78 0.646 0.491 1"/>
    </body>
    <body name="TVStand_0" pos="3.77 3.4525 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.71481 0.22 0.25" pos="0 0 0.25" rgba="0.45 0.297 0.142 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.68481 0.006 0.105" pos="0 0.223 0.125" rgba="0.408 0.271 0.196 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.68481 0.006 0.105" pos="0 0.223 0.375" rgba="0.408 0.271 0.196 1"/>
    </body>
    <body name="ArmChair_0" pos="1.4489 3.81 0" quat="0 0 0 -1">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44941 0.43 0.2" pos="0 0 0.2" rgba="0.509 0.265 0.208 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34941 0.33 0.06" pos="0 0.08 0.46" rgba="0.621 0.323 0.254 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44941 0.09 0.2" pos="0 -0.34 0.6" rgba="0.509 0.265 0.208 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39941 0 0.52" rgba="0.509 0.265 0.208 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39941 0 0.52" rgba="0.509 0.265 0.208 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="2.3647 4.06 0" quat="0 0 0 -1">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.4466 0 0.9" rgba="0.562 0.411 0.212 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.4466 0 0.9" rgba="0.562 0.411 0.212 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.4616 0.01 0.9" pos="0 -0.17 0.9" rgba="0.45 0.329 0.17 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.4316 0.17 0.015" pos="0 0.01 0.04" rgba="0.562 0.411 0.212 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.4316 0.17 0.015" pos="0 0.01 0.5" rgba="0.562 0.411 0.212 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.4316 0.17 0.015" pos="0 0.01 0.95" rgba="0.562 0.411 0.212 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.4316 0.17 0.015" pos="0 0.01 1.4" rgba="0.562 0.411 0.212 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.4316 0.17 0.015" pos="0 0.01 1.78" rgba="0.562 0.411 0.212 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.1588 2.35 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.911 0.936 0.925 1"/>
    </body>
    <body name="Painting_0" pos="4.9667 0 1.4948" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.3178 0.015 0.29754" pos="0 0.015 0.29754" rgba="0.436 0.262 0.138 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.2678 0.003 0.24754" pos="0 0.032 0.29754" rgba="0.729 0.648 0.565 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12051 0.003 0.09902" pos="-0.08034 0.036 0.35705" rgba="0.828 0.201 0.217 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08034 0.003 0.08664" pos="0.09373 0.036 0.23803" rgba="0.27 0.709 0.387 1"/>
    </body>
    <body name="Painting_1" pos="0 3.2962 1.4505" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.36077 0.015 0.28509" pos="0 0.015 0.28509" rgba="0.534 0.377 0.232 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.31077 0.003 0.23509" pos="0 0.032 0.28509" rgba="0.261 0.413 0.668 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.13984 0.003 0.09404" pos="-0.09323 0.036 0.34211" rgba="0.24 0.557 0.838 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.09323 0.003 0.08228" pos="0.10877 0.036 0.22808" rgba="0.583 0.299 0.72 1"/>
    </body>
    <body name="Painting_2" pos="4.753 2.5 1.2773" quat="0 0 0 -1">
      <geom name="Painting_2_g0" type="box" group="1" size="0.43996 0.015 0.22728" pos="0 0.015 0.22728" rgba="0.665 0.466 0.345 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.38996 0.003 0.17728" pos="0 0.032 0.22728" rgba="0.565 0.305 0.324 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.17548 0.003 0.07091" pos="-0.11699 0.036 0.27273" rgba="0.985 0.787 0.229 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.11699 0.003 0.06205" pos="0.13649 0.036 0.18182" rgba="0.85 0.227 0.188 1"/>
    </body>
    <body name="Shelf_0" pos="0.965 4.25 1.5332" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.792 0.623 0.537 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.16 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.61 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.56 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.65 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="4 3.365 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.455 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.405 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.495 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="5.5 1.91 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.7522 3.4308 0.4997" quat="0.68284 1e-05 1e-05 0.73057">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.52116 0.025 0.30227" pos="0 -0.02 0.44227" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.50116 0.004 0.28227" pos="0 0.007 0.44227" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.59 2.3501 0.4197" quat="0.99512 6e-05 -1e-05 -0.0987">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.667 0.735 0.694 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.667 0.735 0.694 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.7178 4.0551 0.0547" quat="0.99816 0 0 -0.06071">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.5896 2.6741 0.5197" quat="0.94923 1e-05 1e-05 -0.31457">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.318 0.693 0.365 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.191 0.529 0.822 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.612 0.337 0.731 1"/>
    </body>
    <body name="KeyChain_0" pos="0.3614 1.6079 0.5197" quat="0.49189 0 -4e-05 0.87066">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CreditCard_0" pos="0.3855 3.0861 0.5197" quat="0.97431 0 0 0.22522">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.336 0.666 0.339 1"/>
    </body>
    <body name="Book_0" pos="2.3435 4.0524 0.9647" quat="0.86589 0 0 -0.50024">
      <geom name="Book_0_g0" type="box" group="1" size="0.095 0.1088 0.0214" pos="0 0 0.0214" rgba="0.306 0.317 0.368 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1038 0.0184" pos="0.0955 0 0.0214" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TissueBox_0" pos="0.5282 1.7892 0.5197" quat="0.19222 0 0 -0.98135">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0575" pos="0 0 0.0575" rgba="0.951 0.949 0.939 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.115" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Cup_0" pos="3.7079 4.0933 0.4997" quat="0.73852 5e-05 2e-05 0.67423">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.268 0.671 0.34 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Plate_0" pos="1.3096 3.7702 0.5197" quat="0.99889 -1e-05 0 -0.04701">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.718 0.817 0.91 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.718 0.817 0.91 1"/>
    </body>
    <body name="WateringCan_0" pos="0.6142 3.0571 0.5197" quat="0.68143 2e-05 0 -0.73188">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.798 0.317 0.211 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.798 0.317 0.211 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.798 0.317 0.211 1"/>
    </body>
    <body name="Newspaper_0" pos="0.4435 2.276 0.5197" quat="0.06116 0 0 -0.99813">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1426 0.2064 0.0057" pos="0 0 0.0057" rgba="0.898 0.833 0.817 1"/>
    </body>
    <body name="Bowl_0" pos="2.5286 4.0443 0.0547" quat="0.04175 -7e-05 -4e-05 -0.99913">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.262 0.715 0.318 1"/>
    </body>
    <body name="RemoteControl_1" pos="2.3775 4.0826 1.4147" quat="0.66002 0 0 -0.75125">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_1" pos="1.7355 1.9702 0.4197" quat="0.93236 1e-05 1e-05 -0.36153">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.322 0.51 0.61 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.223 0.586 0.832 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.865 0.186 0.165 1"/>
    </body>
  </worldbody>
</mujoco>
