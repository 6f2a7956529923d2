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
    <material name="floor" rgba="0.55 0.42 0.3 1"/>
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.425 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.325 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.525 2.275 0.05" material="floor" pos="2.375 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.525 2.275 0.05" material="wall" pos="2.375 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.475 0.05 1.25" material="wall" pos="2.375 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.225 0.05 1.25" material="wall" pos="4.8 2.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.48 0.05 1.25" material="wall" pos="4.37 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.44 4.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.44 4.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="3.11 4.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.545 0.05 1.25" material="wall" pos="1.445 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="0.44 1.2543 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.92845 0.43 0.2" pos="0 0 0.2" rgba="0.252 0.239 0.289 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.82845 0.33 0.06" pos="0 0.08 0.46" rgba="0.307 0.292 0.353 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.92845 0.09 0.2" pos="0 -0.34 0.6" rgba="0.252 0.239 0.289 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.87845 0 0.52" rgba="0.252 0.239 0.289 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.87845 0 0.52" rgba="0.252 0.239 0.289 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.64 1.2543 0" quat="0.70711 0 0 -0.70711">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.575 0.32 0.025" pos="0 0 0.395" rgba="0.403 0.315 0.196 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.515 -0.26 0.185" rgba="0.403 0.315 0.196 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.515 0.26 0.185" rgba="0.403 0.315 0.196 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.515 -0.26 0.185" rgba="0.403 0.315 0.196 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.515 0.26 0.185" rgba="0.403 0.315 0.196 1"/>
    </body>
    <body name="TVStand_0" pos="4.52 0.7985 0" quat="0.70711 0 0 0.70711">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.65037 0.22 0.25" pos="0 0 0.25" rgba="0.782 0.638 0.504 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.62037 0.006 0.105" pos="0 0.223 0.125" rgba="0.769 0.679 0.513 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.62037 0.006 0.105" pos="0 0.223 0.375" rgba="0.769 0.679 0.513 1"/>
    </body>
    <body name="ArmChair_0" pos="0.44 3.2472 0" quat="0.70711 0 0 -0.70711">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.4187 0.43 0.2" pos="0 0 0.2" rgba="0.476 0.376 0.47 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.3187 0.33 0.06" pos="0 0.08 0.46" rgba="0.581 0.458 0.573 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.4187 0.09 0.2" pos="0 -0.34 0.6" rgba="0.476 0.376 0.47 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.3687 0 0.52" rgba="0.476 0.376 0.47 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.3687 0 0.52" rgba="0.476 0.376 0.47 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="2.3677 4.06 0" quat="0 0 0 -1">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.44823 0 0.9" rgba="0.524 0.396 0.211 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.44823 0 0.9" rgba="0.524 0.396 0.211 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.46323 0.01 0.9" pos="0 -0.17 0.9" rgba="0.419 0.317 0.168 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.43323 0.17 0.015" pos="0 0.01 0.04" rgba="0.524 0.396 0.211 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.43323 0.17 0.015" pos="0 0.01 0.5" rgba="0.524 0.396 0.211 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.43323 0.17 0.015" pos="0 0.01 0.95" rgba="0.524 0.396 0.211 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.43323 0.17 0.015" pos="0 0.01 1.4" rgba="0.524 0.396 0.211 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.43323 0.17 0.015" pos="0 0.01 1.78" rgba="0.524 0.396 0.211 1"/>
    </body>
    <body name="SideTable_0" pos="4.515 2.567 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.577" rgba="0.389 0.242 0.13 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.276" pos="-0.202 0 0.276" rgba="0.389 0.242 0.13 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.276" pos="0.202 0 0.276" rgba="0.389 0.242 0.13 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.492" rgba="0.411 0.243 0.168 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.7623 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.897 0.941 0.926 1"/>
    </body>
    <body name="HousePlant_0" pos="0.7357 4.02 0" quat="0 0 0 -1">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.923 0.953 0.93 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.292 0.583 0.281 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.292 0.583 0.281 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.5219 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.904 0.955 0.928 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0 0.7397 1.4121" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.33899 0.015 0.24909" pos="0 0.015 0.24909" rgba="0.089 0.093 0.105 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.28899 0.003 0.19909" pos="0 0.032 0.24909" rgba="0.361 0.617 0.478 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13005 0.003 0.07964" pos="-0.0867 0.036 0.29891" rgba="0.21 0.583 0.875 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.0867 0.003 0.06968" pos="0.10115 0.036 0.19928" rgba="0.62 0.338 0.691 1"/>
    </body>
    <body name="Painting_1" pos="3.6822 0 1.2221" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.47025 0.015 0.26215" pos="0 0.015 0.26215" rgba="0.819 0.686 0.404 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.42025 0.003 0.21215" pos="0 0.032 0.26215" rgba="0.797 0.589 0.492 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.18911 0.003 0.08486" pos="-0.12607 0.036 0.31458" rgba="0.575 0.297 0.693 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.12607 0.003 0.07425" pos="0.14709 0.036 0.20972" rgba="0.177 0.568 0.846 1"/>
    </body>
    <body name="Painting_2" pos="1.4562 4.25 1.4943" quat="0 0 0 -1">
      <geom name="Painting_2_g0" type="box" group="1" size="0.35357 0.015 0.28294" pos="0 0.015 0.28294" rgba="0.573 0.371 0.183 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.30357 0.003 0.23294" pos="0 0.032 0.28294" rgba="0.408 0.524 0.49 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.13661 0.003 0.09318" pos="-0.09107 0.036 0.33953" rgba="0.96 0.789 0.161 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.09107 0.003 0.08153" pos="0.10625 0.036 0.22635" rgba="0.234 0.545 0.839 1"/>
    </body>
    <body name="Window_0" pos="2.21 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.61 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.56 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.65 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="4.75 1.46 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.54 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.49 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.58 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.09 4.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="4.4763 0.8197 0.4997" quat="0.7065 1e-05 -1e-05 -0.70772">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.46025 0.025 0.26694" pos="0 -0.02 0.40694" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.44025 0.004 0.24694" pos="0 0.007 0.40694" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.5925 0.9439 0.4197" quat="0.86271 5e-05 -3e-05 -0.5057">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.157 0.153 0.163 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.157 0.153 0.163 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="0.5359 1.6689 0.5197" quat="0.90742 0 0 -0.42023">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="1.7954 1.5115 0.4197" quat="0.37462 -1e-05 1e-05 0.92718">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.282 0.725 0.314 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.917 0.488 0.188 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.876 0.216 0.216 1"/>
    </body>
    <body name="CellPhone_0" pos="2.461 4.069 0.5147" quat="0.27081 0 0 0.96263">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.157 0.151 0.204 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Plate_0" pos="0.5184 0.6449 0.5197" quat="0.13827 -1e-05 -2e-05 0.99039">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.7 0.787 0.88 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.7 0.787 0.88 1"/>
    </body>
    <body name="Watch_0" pos="2.1802 3.9583 0.0547" quat="0.69911 0 0 -0.71502">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.109 0.044 0.055 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Cup_0" pos="2.0806 4.012 0.9647" quat="0.07853 0 0 -0.99691">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.868 0.488 0.148 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Statue_0" pos="1.5251 1.5158 0.4197" quat="0.43866 0 0 0.89865">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.613 0.477 0.319 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.613 0.477 0.319 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.613 0.477 0.319 1"/>
    </body>
    <body name="Candle_0" pos="0.4984 1.207 0.5197" quat="0.6493 -1e-05 -3e-05 0.76053">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.939 0.939 0.859 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Book_0" pos="0.5304 3.1968 0.5197" quat="0.78687 0 0 -0.61712">
      <geom name="Book_0_g0" type="box" group="1" size="0.0891 0.1051 0.0209" pos="0 0 0.0209" rgba="0.627 0.322 0.282 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1001 0.0179" pos="0.0896 0 0.0209" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CreditCard_0" pos="4.379 2.4616 0.6017" quat="0.66915 0 0 -0.74313">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.908 0.505 0.15 1"/>
    </body>
    <body name="KeyChain_0" pos="2.312 3.9662 0.9647" quat="0.06189 -1e-05 -3e-05 -0.99808">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
  </worldbody>
</mujoco>
