<mujoco model="living_room_train_16">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.8 1.65 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.2 3.85 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.15 2.9 0.05" material="floor" pos="3 2.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.15 2.9 0.05" material="wall" pos="3 2.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="3.1 0.05 1.25" material="wall" pos="3 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.85 0.05 1.25" material="wall" pos="6.05 2.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="3.1 0.05 1.25" material="wall" pos="3 5.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.66 0.05 1.25" material="wall" pos="-0.05 3.94 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.83 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.83 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.5 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.74 0.05 1.25" material="wall" pos="-0.05 0.64 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="5.56 3.4039 0" quat="0.70711 0 0 0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.94927 0.43 0.2" pos="0 0 0.2" rgba="0.24 0.241 0.292 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.84927 0.33 0.06" pos="0 0.08 0.46" rgba="0.293 0.294 0.356 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.94927 0.09 0.2" pos="0 -0.34 0.6" rgba="0.24 0.241 0.292 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.89927 0 0.52" rgba="0.24 0.241 0.292 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.89927 0 0.52" rgba="0.24 0.241 0.292 1"/>
    </body>
    <body name="CoffeeTable_0" pos="4.384 3.4039 0" quat="0.70711 0 0 0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.455 0.296 0.025" pos="0 0 0.395" rgba="0.671 0.476 0.332 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.395 -0.236 0.185" rgba="0.671 0.476 0.332 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.395 0.236 0.185" rgba="0.671 0.476 0.332 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.395 -0.236 0.185" rgba="0.671 0.476 0.332 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.395 0.236 0.185" rgba="0.671 0.476 0.332 1"/>
    </body>
    <body name="TVStand_0" pos="0.23 3.7199 0" quat="0.70711 0 0 -0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.68143 0.22 0.25" pos="0 0 0.25" rgba="0.457 0.25 0.2 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.65143 0.006 0.105" pos="0 0.223 0.125" rgba="0.633 0.526 0.32 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.65143 0.006 0.105" pos="0 0.223 0.375" rgba="0.633 0.526 0.32 1"/>
    </body>
    <body name="ArmChair_0" pos="3.4657 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.45525 0.43 0.2" pos="0 0 0.2" rgba="0.235 0.265 0.292 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.35525 0.33 0.06" pos="0 0.08 0.46" rgba="0.287 0.324 0.357 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.45525 0.09 0.2" pos="0 -0.34 0.6" rgba="0.235 0.265 0.292 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.40525 0 0.52" rgba="0.235 0.265 0.292 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.40525 0 0.52" rgba="0.235 0.265 0.292 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.6674 0.19 0" quat="1 0 0 0">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.39926 0 0.9" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.39926 0 0.9" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.41426 0.01 0.9" pos="0 -0.17 0.9" rgba="0.62 0.5 0.423 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 0.04" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 0.5" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 0.95" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 1.4" rgba="0.775 0.626 0.529 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.38426 0.17 0.015" pos="0 0.01 1.78" rgba="0.775 0.626 0.529 1"/>
    </body>
    <body name="FloorLamp_0" pos="2.4999 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.884 0.883 0.777 1"/>
    </body>
    <body name="Ottoman_0" pos="1.2786 2.991 0" quat="0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.3 0.362 0.5 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.352 0.426 0.588 1"/>
    </body>
    <body name="Painting_0" pos="6 1.3479 1.3053" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.36053 0.015 0.24745" pos="0 0.015 0.24745" rgba="0.784 0.707 0.431 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.31053 0.003 0.19745" pos="0 0.032 0.24745" rgba="0.605 0.481 0.514 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13974 0.003 0.07898" pos="-0.09316 0.036 0.29693" rgba="0.182 0.557 0.889 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09316 0.003 0.06911" pos="0.10868 0.036 0.19796" rgba="0.853 0.182 0.239 1"/>
    </body>
    <body name="Painting_1" pos="3.1311 5.5 1.4612" quat="0 0 0 -1">
      <geom name="Painting_1_g0" type="box" group="1" size="0.44221 0.015 0.255" pos="0 0.015 0.255" rgba="0.418 0.31 0.155 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.39221 0.003 0.205" pos="0 0.032 0.255" rgba="0.336 0.385 0.515 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.1765 0.003 0.082" pos="-0.11766 0.036 0.306" rgba="0.898 0.499 0.184 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.11766 0.003 0.07175" pos="0.13727 0.036 0.204" rgba="0.601 0.305 0.691 1"/>
    </body>
    <body name="Painting_2" pos="6 3.339 1.3365" quat="0.70711 0 0 0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.31382 0.015 0.2602" pos="0 0.015 0.2602" rgba="0.579 0.363 0.259 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.26382 0.003 0.2102" pos="0 0.032 0.2602" rgba="0.679 0.385 0.228 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.11872 0.003 0.08408" pos="-0.07915 0.036 0.31224" rgba="0.566 0.26 0.705 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.07915 0.003 0.07357" pos="0.09234 0.036 0.20816" rgba="0.976 0.754 0.164 1"/>
    </body>
    <body name="Window_0" pos="3.495 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.635 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.585 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.675 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.18 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="0.2565 3.6818 0.4997" quat="0.72394 1e-05 -1e-05 -0.68986">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.53956 0.025 0.31295" pos="0 -0.02 0.45295" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.51956 0.004 0.29295" pos="0 0.007 0.45295" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="5.5005 3.2233 0.5197" quat="0.96816 5e-05 1e-05 0.25034">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.172 0.183 0.169 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.172 0.183 0.169 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.4538 0.2294 1.4147" quat="0.9211 0 0 0.38933">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="1.1757 3.0957 0.4397" quat="0.81595 1e-05 1e-05 -0.57813">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.899 0.519 0.17 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.28 0.7 0.319 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.868 0.489 0.188 1"/>
    </body>
    <body name="Cup_0" pos="0.7773 0.14 0.0547" quat="0.99163 0 0 -0.1291">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.873 0.216 0.182 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Candle_0" pos="3.554 0.3181 0.5197" quat="0.01687 0 0 -0.99986">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.918 0.834 0.506 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Pillow_0" pos="4.4016 3.3376 0.4197" quat="0.72617 -5e-05 -0.00012 0.68751">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.919 0.902 0.89 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.919 0.902 0.89 1"/>
    </body>
    <body name="Box_0" pos="5.4912 3.9476 0.5197" quat="0.85521 0 0 -0.51829">
      <geom name="Box_0_g0" type="box" group="1" size="0.1369 0.1351 0.0894" pos="0 0 0.0894" rgba="0.784 0.685 0.418 1"/>
    </body>
    <body name="CreditCard_0" pos="1.2658 2.8578 0.4397" quat="0.62528 0 0 -0.7804">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.924 0.788 0.235 1"/>
    </body>
    <body name="Watch_0" pos="0.4122 0.2083 0.9647" quat="0.15652 0 0 -0.98767">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.66 0.7 0.706 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Book_0" pos="0.668 0.1925 0.9647" quat="0.9778 0 0 -0.20956">
      <geom name="Book_0_g0" type="box" group="1" size="0.0798 0.1082 0.0123" pos="0 0 0.0123" rgba="0.217 0.586 0.831 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1032 0.0093" pos="0.0803 0 0.0123" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CellPhone_0" pos="3.2943 0.6417 0.5197" quat="0.86743 0 0 0.49757">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.965 0.893 0.937 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
