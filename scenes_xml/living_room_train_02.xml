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
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.8 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.2 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.15 2.4 0.05" material="floor" pos="3 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.15 2.4 0.05" material="wall" pos="3 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="3.1 0.05 1.25" material="wall" pos="3 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.52 0.05 1.25" material="wall" pos="6.05 0.42 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="6.05 1.39 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="6.03 1.39 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.985 1.72 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.505 0.05 1.25" material="wall" pos="6.05 2.345 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.925 0.05 1.25" material="wall" pos="5.175 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.925 0.05 1.25" material="wall" pos="4.3 3.675 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 2.4439 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.99931 0.43 0.2" pos="0 0 0.2" rgba="0.487 0.251 0.207 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.89931 0.33 0.06" pos="0 0.08 0.46" rgba="0.594 0.306 0.253 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.99931 0.09 0.2" pos="0 -0.34 0.6" rgba="0.487 0.251 0.207 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.94931 0 0.52" rgba="0.487 0.251 0.207 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.94931 0 0.52" rgba="0.487 0.251 0.207 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.626 2.4439 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.466 0.306 0.025" pos="0 0 0.395" rgba="0.78 0.646 0.491 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.406 -0.246 0.185" rgba="0.78 0.646 0.491 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.406 0.246 0.185" rgba="0.78 0.646 0.491 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.406 -0.246 0.185" rgba="0.78 0.646 0.491 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.406 0.246 0.185" rgba="0.78 0.646 0.491 1"/>
    </body>
    <body name="TVStand_0" pos="4.02 3.7025 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.71481 0.22 0.25" pos="0 0 0.25" rgba="0.45 0.297 0.142 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.68481 0.006 0.105" pos="0 0.223 0.125" rgba="0.408 0.271 0.196 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.68481 0.006 0.105" pos="0 0.223 0.375" rgba="0.408 0.271 0.196 1"/>
    </body>
    <body name="ArmChair_0" pos="3.5919 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44941 0.43 0.2" pos="0 0 0.2" rgba="0.509 0.265 0.208 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34941 0.33 0.06" pos="0 0.08 0.46" rgba="0.621 0.323 0.254 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44941 0.09 0.2" pos="0 -0.34 0.6" rgba="0.509 0.265 0.208 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39941 0 0.52" rgba="0.509 0.265 0.208 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39941 0 0.52" rgba="0.509 0.265 0.208 1"/>
    </body>
    <body name="SideTable_0" pos="2.3804 4.265 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.231 0.225 0.025" pos="0 0 0.551" rgba="0.675 0.535 0.317 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.263" pos="-0.201 0 0.263" rgba="0.675 0.535 0.317 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.263" pos="0.201 0 0.263" rgba="0.675 0.535 0.317 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.181 0.01 0.06" pos="0 0.195 0.466" rgba="0.385 0.273 0.176 1"/>
    </body>
    <body name="Painting_0" pos="5.4493 0 1.4948" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.3178 0.015 0.29754" pos="0 0.015 0.29754" rgba="0.436 0.262 0.138 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.2678 0.003 0.24754" pos="0 0.032 0.29754" rgba="0.729 0.648 0.565 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12051 0.003 0.09902" pos="-0.08034 0.036 0.35705" rgba="0.828 0.201 0.217 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08034 0.003 0.08664" pos="0.09373 0.036 0.23803" rgba="0.27 0.709 0.387 1"/>
    </body>
    <body name="Painting_1" pos="0 3.5066 1.4505" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.36077 0.015 0.28509" pos="0 0.015 0.28509" rgba="0.534 0.377 0.232 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.31077 0.003 0.23509" pos="0 0.032 0.28509" rgba="0.261 0.413 0.668 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.13984 0.003 0.09404" pos="-0.09323 0.036 0.34211" rgba="0.24 0.557 0.838 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.09323 0.003 0.08228" pos="0.10877 0.036 0.22808" rgba="0.583 0.299 0.72 1"/>
    </body>
    <body name="Painting_2" pos="4.25 3.8126 1.5006" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.43996 0.015 0.22728" pos="0 0.015 0.22728" rgba="0.665 0.466 0.345 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.38996 0.003 0.17728" pos="0 0.032 0.22728" rgba="0.565 0.305 0.324 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.17548 0.003 0.07091" pos="-0.11699 0.036 0.27273" rgba="0.985 0.787 0.229 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.11699 0.003 0.06205" pos="0.13649 0.036 0.18182" rgba="0.85 0.227 0.188 1"/>
    </body>
    <body name="Window_0" pos="4.375 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.465 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.415 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.505 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="0 1.425 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.445 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.395 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.485 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="6 2.04 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="4.0416 3.6017 0.4997" quat="0.67684 1e-05 -1e-05 -0.73613">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.47413 0.025 0.275" pos="0 -0.02 0.415" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.45413 0.004 0.255" pos="0 0.007 0.415" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="0.4814 3.0185 0.5197" quat="0.98117 5e-05 -1e-05 -0.19314">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.667 0.695 0.728 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.667 0.695 0.728 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.7681 2.449 0.4197" quat="0.18262 0 0 -0.98318">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="2.3892 4.3089 0.5757" quat="0.67348 -1e-05 1e-05 0.73921">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.934 0.777 0.232 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.876 0.518 0.155 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.319 0.719 0.332 1"/>
    </body>
    <body name="Candle_0" pos="3.7269 0.3039 0.5197" quat="0.69958 0 0 -0.71456">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.837 0.231 0.18 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="TissueBox_0" pos="0.4131 1.8517 0.5197" quat="0.49189 0 0 0.87066">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0585" pos="0 0 0.0585" rgba="0.914 0.778 0.848 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.117" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="0.5553 2.433 0.5197" quat="0.49116 0 0 0.87107">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.21 0.216 0.166 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Newspaper_0" pos="3.554 0.5772 0.5197" quat="0.65901 0 0 -0.75214">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1443 0.2082 0.0045" pos="0 0 0.0045" rgba="0.903 0.844 0.808 1"/>
    </body>
    <body name="Cup_0" pos="0.6397 3.2486 0.5197" quat="0.68143 2e-05 -4e-05 -0.73188">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.283 0.688 0.314 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Bowl_0" pos="4.0381 4.2434 0.4997" quat="0.60936 -4e-05 -7e-05 -0.79289">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.886 0.53 0.168 1"/>
    </body>
    <body name="KeyChain_0" pos="2.5437 4.3143 0.5757" quat="0.67258 4e-05 2e-05 0.74002">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CreditCard_0" pos="0.631 1.8831 0.5197" quat="0.95884 0 0 -0.28394">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.622 0.31 0.71 1"/>
    </body>
    <body name="Plate_0" pos="1.5345 2.5748 0.4197" quat="0.99923 -1e-05 0 -0.03931">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.914 0.938 0.913 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.914 0.938 0.913 1"/>
    </body>
    <body name="WateringCan_0" pos="1.5745 2.1826 0.4197" quat="0.48132 -2e-05 -1e-05 0.87655">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.271 0.563 0.343 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.271 0.563 0.343 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.271 0.563 0.343 1"/>
    </body>
  </worldbody>
</mujoco>
