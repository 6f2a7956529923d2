<mujoco model="living_room_test_04">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.875 1.575 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.375 3.675 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.275 2.775 0.05" material="floor" pos="3.125 2.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.275 2.775 0.05" material="wall" pos="3.125 2.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="3.225 0.05 1.25" material="wall" pos="3.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.725 0.05 1.25" material="wall" pos="6.3 2.625 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.46 0.05 1.25" material="wall" pos="4.89 5.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.98 5.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.98 5.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="2.65 5.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.315 0.05 1.25" material="wall" pos="1.215 5.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.725 0.05 1.25" material="wall" pos="-0.05 2.625 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="2.0153 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.07612 0.43 0.2" pos="0 0 0.2" rgba="0.593 0.547 0.445 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.97612 0.33 0.06" pos="0 0.08 0.46" rgba="0.723 0.667 0.543 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.07612 0.09 0.2" pos="0 -0.34 0.6" rgba="0.593 0.547 0.445 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-1.02612 0 0.52" rgba="0.593 0.547 0.445 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="1.02612 0 0.52" rgba="0.593 0.547 0.445 1"/>
    </body>
    <body name="CoffeeTable_0" pos="2.0153 1.575 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.539 0.255 0.025" pos="0 0 0.395" rgba="0.788 0.664 0.5 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.479 -0.195 0.185" rgba="0.788 0.664 0.5 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.479 0.195 0.185" rgba="0.788 0.664 0.5 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.479 -0.195 0.185" rgba="0.788 0.664 0.5 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.479 0.195 0.185" rgba="0.788 0.664 0.5 1"/>
    </body>
    <body name="TVStand_0" pos="1.1446 5.02 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.78176 0.22 0.25" pos="0 0 0.25" rgba="0.515 0.349 0.233 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.75176 0.006 0.105" pos="0 0.223 0.125" rgba="0.548 0.346 0.225 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.75176 0.006 0.105" pos="0 0.223 0.375" rgba="0.548 0.346 0.225 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 0.625 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44761 0.43 0.2" pos="0 0 0.2" rgba="0.44 0.362 0.482 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34761 0.33 0.06" pos="0 0.08 0.46" rgba="0.537 0.442 0.588 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44761 0.09 0.2" pos="0 -0.34 0.6" rgba="0.44 0.362 0.482 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39761 0 0.52" rgba="0.44 0.362 0.482 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39761 0 0.52" rgba="0.44 0.362 0.482 1"/>
    </body>
    <body name="FloorLamp_0" pos="6.1 4.8554 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.981 0.9 0.746 1"/>
    </body>
    <body name="Desk_0" pos="5.94 1.6071 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.616 0.3 0.025" pos="0 0 0.725" rgba="0.681 0.475 0.3 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.586 0 0.35" rgba="0.681 0.475 0.3 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.586 0 0.35" rgba="0.681 0.475 0.3 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.566 0.01 0.06" pos="0 0.27 0.64" rgba="0.53 0.34 0.258 1"/>
    </body>
    <body name="Painting_0" pos="5.0376 0 1.4809" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.45513 0.015 0.256" pos="0 0.015 0.256" rgba="0.395 0.294 0.167 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.40513 0.003 0.206" pos="0 0.032 0.256" rgba="0.709 0.563 0.629 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18231 0.003 0.0824" pos="-0.12154 0.036 0.3072" rgba="0.867 0.49 0.141 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12154 0.003 0.0721" pos="0.14179 0.036 0.2048" rgba="0.581 0.271 0.688 1"/>
    </body>
    <body name="Painting_1" pos="0 3.2232 1.2666" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_1_g0" type="box" group="1" size="0.48654 0.015 0.24476" pos="0 0.015 0.24476" rgba="0.805 0.688 0.389 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.43654 0.003 0.19476" pos="0 0.032 0.24476" rgba="0.651 0.561 0.633 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.19644 0.003 0.07791" pos="-0.13096 0.036 0.29372" rgba="0.16 0.587 0.832 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.13096 0.003 0.06817" pos="0.15279 0.036 0.19581" rgba="0.163 0.572 0.864 1"/>
    </body>
    <body name="Window_0" pos="0 4.425 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.415 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.365 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.455 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.33 5.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="1.0324 4.9986 0.4997" quat="0.00199 0 -2e-05 -1">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.46799 0.025 0.27143" pos="0 -0.02 0.41143" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.44799 0.004 0.25143" pos="0 0.007 0.41143" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="2.4803 0.4758 0.5197" quat="0.35048 2e-05 -5e-05 -0.93657">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.169 0.178 0.24 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.169 0.178 0.24 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.7913 5.1493 0.4997" quat="0.58387 0 0 -0.81185">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="6.0725 1.3278 0.7497" quat="0.1881 -1e-05 0 0.98215">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.223 0.536 0.881 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.939 0.526 0.153 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.956 0.715 0.207 1"/>
    </body>
    <body name="Newspaper_0" pos="1.4613 0.5129 0.5197" quat="0.58107 0 0 -0.81385">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.158 0.2031 0.0051" pos="0 0 0.0051" rgba="0.873 0.907 0.828 1"/>
    </body>
    <body name="Statue_0" pos="2.0609 1.6971 0.4197" quat="0.9368 0 0 0.34986">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.826 0.849 0.762 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.826 0.849 0.762 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.826 0.849 0.762 1"/>
    </body>
    <body name="Watch_0" pos="2.058 0.5417 0.5197" quat="0.99854 0 0 0.05409">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.474 0.281 0.193 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Plate_0" pos="0.4702 0.5062 0.5197" quat="0.45159 0 0 -0.89223">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.911 0.932 0.898 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.911 0.932 0.898 1"/>
    </body>
    <body name="Candle_0" pos="0.6064 0.8454 0.5197" quat="0.38964 0 0 0.92097">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.797 0.171 0.166 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CellPhone_0" pos="1.8876 1.5694 0.4197" quat="0.55178 0 0 0.83399">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.901 0.913 0.939 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Book_0" pos="6.0434 1.7134 0.7497" quat="0.43246 0 0 -0.90165">
      <geom name="Book_0_g0" type="box" group="1" size="0.0991 0.1086 0.0109" pos="0 0 0.0109" rgba="0.606 0.304 0.689 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1036 0.0079" pos="0.0996 0 0.0109" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Bowl_0" pos="5.7826 2.0754 0.7497" quat="0.7748 -2e-05 -8e-05 -0.6322">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.897 0.954 0.878 1"/>
    </body>
    <body name="RemoteControl_1" pos="5.7808 1.7069 0.7497" quat="0.99933 0 0 0.03654">
      <geom name="RemoteControl_1_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_1_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_1_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
  </worldbody>
</mujoco>
