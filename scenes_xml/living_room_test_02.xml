<mujoco model="living_room_test_02">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.575 1.425 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.675 3.325 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.775 2.525 0.05" material="floor" pos="2.625 2.375 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.775 2.525 0.05" material="wall" pos="2.625 2.375 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.38 0.05 1.25" material="wall" pos="5.3 1.28 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.3 3.11 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.28 3.11 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.235 3.44 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.645 0.05 1.25" material="wall" pos="5.3 4.205 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.725 0.05 1.25" material="wall" pos="2.625 4.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.475 0.05 1.25" material="wall" pos="-0.05 2.375 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="2.0398 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.93175 0.43 0.2" pos="0 0 0.2" rgba="0.393 0.441 0.339 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.83175 0.33 0.06" pos="0 0.08 0.46" rgba="0.479 0.538 0.413 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.93175 0.09 0.2" pos="0 -0.34 0.6" rgba="0.393 0.441 0.339 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.88175 0 0.52" rgba="0.393 0.441 0.339 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.88175 0 0.52" rgba="0.393 0.441 0.339 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.0398 1.594 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.573 0.274 0.025" pos="0 0 0.395" rgba="0.676 0.499 0.326 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.513 -0.214 0.185" rgba="0.676 0.499 0.326 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.513 0.214 0.185" rgba="0.676 0.499 0.326 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.513 -0.214 0.185" rgba="0.676 0.499 0.326 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.513 0.214 0.185" rgba="0.676 0.499 0.326 1"/>
    </body>
    <body name="TVStand_0" pos="3.9895 4.52 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.79388 0.22 0.25" pos="0 0 0.25" rgba="0.417 0.242 0.167 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.76388 0.006 0.105" pos="0 0.223 0.125" rgba="0.773 0.69 0.479 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.76388 0.006 0.105" pos="0 0.223 0.375" rgba="0.773 0.69 0.479 1"/>
    </body>
    <body name="ArmChair_0" pos="4.81 1.7027 0" quat="0.70711 0 0 0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.43759 0.43 0.2" pos="0 0 0.2" rgba="0.268 0.352 0.495 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.33759 0.33 0.06" pos="0 0.08 0.46" rgba="0.327 0.43 0.603 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.43759 0.09 0.2" pos="0 -0.34 0.6" rgba="0.268 0.352 0.495 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.38759 0 0.52" rgba="0.268 0.352 0.495 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.38759 0 0.52" rgba="0.268 0.352 0.495 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="0.19 1.4746 0" quat="0.70711 0 0 -0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.41093 0 0.9" rgba="0.658 0.536 0.333 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.41093 0 0.9" rgba="0.658 0.536 0.333 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.42593 0.01 0.9" pos="0 -0.17 0.9" rgba="0.527 0.429 0.266 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.39593 0.17 0.015" pos="0 0.01 0.04" rgba="0.658 0.536 0.333 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.39593 0.17 0.015" pos="0 0.01 0.5" rgba="0.658 0.536 0.333 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.39593 0.17 0.015" pos="0 0.01 0.95" rgba="0.658 0.536 0.333 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.39593 0.17 0.015" pos="0 0.01 1.4" rgba="0.658 0.536 0.333 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.39593 0.17 0.015" pos="0 0.01 1.78" rgba="0.658 0.536 0.333 1"/>
    </body>
    <body name="Painting_0" pos="0 3.5431 1.5263" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.45633 0.015 0.22196" pos="0 0.015 0.22196" rgba="0.79 0.672 0.502 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.40633 0.003 0.17196" pos="0 0.032 0.22196" rgba="0.472 0.496 0.48 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18285 0.003 0.06878" pos="-0.1219 0.036 0.26635" rgba="0.331 0.735 0.371 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.1219 0.003 0.06019" pos="0.14221 0.036 0.17757" rgba="0.266 0.717 0.342 1"/>
    </body>
    <body name="Painting_1" pos="4.0741 4.75 1.5263" quat="0 0 0 -1">
      <geom name="Painting_1_g0" type="box" group="1" size="0.45471 0.015 0.30439" pos="0 0.015 0.30439" rgba="0.811 0.651 0.498 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.40471 0.003 0.25439" pos="0 0.032 0.30439" rgba="0.69 0.268 0.229 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.18212 0.003 0.10176" pos="-0.12141 0.036 0.36527" rgba="0.853 0.195 0.169 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.12141 0.003 0.08904" pos="0.14165 0.036 0.24351" rgba="0.927 0.473 0.113 1"/>
    </body>
    <body name="Window_0" pos="1.685 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.665 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.615 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.705 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="2.545 4.75 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.455 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.405 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.495 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="5.25 3.76 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.8798 4.4927 0.4997" quat="0.00637 0 -2e-05 -0.99998">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.5348 0.025 0.31019" pos="0 -0.02 0.45019" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.5148 0.004 0.29019" pos="0 0.007 0.45019" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.2234 1.5889 0.4197" quat="0.77175 4e-05 4e-05 0.63593">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.683 0.713 0.732 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.683 0.713 0.732 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.4496 0.3791 0.5197" quat="0.86352 0 0 0.50431">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="4.5769 4.4952 0.4997" quat="0.35601 -1e-05 1e-05 0.93448">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.896 0.921 0.927 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.922 0.534 0.145 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.847 0.18 0.231 1"/>
    </body>
    <body name="CreditCard_0" pos="1.352 0.5311 0.5197" quat="0.04231 0 0 0.9991">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.872 0.535 0.116 1"/>
    </body>
    <body name="Cup_0" pos="1.9903 0.7164 0.5197" quat="0.71506 1e-05 -5e-05 -0.69907">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.604 0.262 0.695 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="KeyChain_0" pos="2.0354 0.4462 0.5197" quat="0.40905 1e-05 -2e-05 0.91251">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Statue_0" pos="0.2677 1.2105 0.9647" quat="0.85514 0 0 0.5184">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.292 0.309 0.299 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.292 0.309 0.299 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.292 0.309 0.299 1"/>
    </body>
    <body name="TissueBox_0" pos="1.5495 0.4133 0.5197" quat="0.97682 0 0 -0.21406">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0518" pos="0 0 0.0518" rgba="0.92 0.786 0.886 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1036" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Book_0" pos="4.7394 1.8317 0.5197" quat="0.84178 0 0 -0.53981">
      <geom name="Book_0_g0" type="box" group="1" size="0.0974 0.1278 0.0123" pos="0 0 0.0123" rgba="0.319 0.309 0.331 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1228 0.0093" pos="0.0979 0 0.0123" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="0.2108 1.642 0.9647" quat="0.36486 8e-05 1e-05 0.93106">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.919 0.486 0.124 1"/>
    </body>
    <body name="Box_0" pos="1.7678 1.5833 0.4197" quat="0.95351 0 0 0.30136">
      <geom name="Box_0_g0" type="box" group="1" size="0.161 0.0912 0.0616" pos="0 0 0.0616" rgba="0.753 0.579 0.381 1"/>
    </body>
    <body name="Watch_0" pos="0.2267 1.5083 0.5147" quat="0.9661 0 0 -0.25818">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.459 0.275 0.174 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="2.6928 0.4689 0.5197" quat="0.87944 0 0 -0.47601">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.93 0.891 0.904 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Candle_0" pos="0.1068 1.2379 1.4147" quat="0.99705 0 0 0.07674">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.929 0.768 0.501 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Vase_1" pos="4.7272 1.5505 0.5197" quat="0.99337 0 1e-05 -0.115">
      <geom name="Vase_1_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.891 0.481 0.165 1"/>
      <geom name="Vase_1_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.957 0.748 0.198 1"/>
      <geom name="Vase_1_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.272 0.716 0.34 1"/>
    </body>
  </worldbody>
</mujoco>
