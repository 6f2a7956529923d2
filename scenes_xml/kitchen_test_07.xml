<mujoco model="kitchen_test_07">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.8 0.8 0.78" rgb2="0.7 0.7 0.68" width="64" height="64"/>
    <material name="floor" texture="floor" texrepeat="2 2" texuniform="true"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 1.9 0.05" material="floor" pos="2.25 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 1.9 0.05" material="wall" pos="2.25 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.51 0.05 1.25" material="wall" pos="4.55 0.41 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.55 1.37 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.53 1.37 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.485 1.7 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.89 0.05 1.25" material="wall" pos="4.55 2.71 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Fridge_0" pos="1.86 0.35 0" quat="1 0 0 0">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.9346" pos="0 0 0.9346" rgba="0.913 0.949 0.901 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.1589" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.49536" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.84114" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_0" pos="2.82 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.519 0.391 0.244 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.838 0.856 0.806 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_1" pos="3.82 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.39 0.27 0.42" pos="0 -0.03 0.46" rgba="0.775 0.698 0.465 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.39 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.4 0.3 0.02" pos="0 0 0.88" rgba="0.891 0.894 0.916 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.34 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_2" pos="4.18 2.45 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_2_g0" type="box" group="1" size="0.49 0.27 0.42" pos="0 -0.03 0.46" rgba="0.557 0.402 0.199 1"/>
      <geom name="CounterTop_2_g1" type="box" group="1" size="0.49 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_2_g2" type="box" group="1" size="0.5 0.3 0.02" pos="0 0 0.88" rgba="0.876 0.841 0.786 1"/>
      <geom name="CounterTop_2_g3" type="box" group="1" size="0.44 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="3.4 3.19 0" quat="0 0 0 -1">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.629 0.524 0.296 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.605 0.606 0.549 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="2.57 3.19 0" quat="0 0 0 -1">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.932 0.918 0.897 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CounterTop_3" pos="1.59 3.18 0" quat="0 0 0 -1">
      <geom name="CounterTop_3_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.515 0.341 0.229 1"/>
      <geom name="CounterTop_3_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_3_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.636 0.591 0.53 1"/>
      <geom name="CounterTop_3_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="2.82 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.6 0.17 0.33" pos="0 0 0.33" rgba="0.56 0.411 0.223 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_1" pos="3.82 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_1_g0" type="box" group="1" size="0.4 0.17 0.33" pos="0 0 0.33" rgba="0.427 0.269 0.166 1"/>
      <geom name="Cabinet_1_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_1_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_1_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_2" pos="4.5 2.45 1.45" quat="0.70711 0 0 0.70711">
      <geom name="Cabinet_2_g0" type="box" group="1" size="0.5 0.17 0.33" pos="0 0 0.33" rgba="0.671 0.502 0.337 1"/>
      <geom name="Cabinet_2_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_2_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_2_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_3" pos="3.4 3.5 1.45" quat="0 0 0 -1">
      <geom name="Cabinet_3_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.512 0.381 0.199 1"/>
      <geom name="Cabinet_3_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_3_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_3_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_4" pos="1.59 3.5 1.45" quat="0 0 0 -1">
      <geom name="Cabinet_4_g0" type="box" group="1" size="0.6 0.17 0.33" pos="0 0 0.33" rgba="0.802 0.652 0.486 1"/>
      <geom name="Cabinet_4_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_4_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_4_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 2.6605 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.931 0.927 0.872 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.04 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.37 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.32 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.41 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.5 2.02 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="4.2951 2.1706 0.9" quat="0.84941 0 0 -0.52773">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.67 0.71 0.729 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="2.4162 0.3582 0.9" quat="0.63284 0 0 -0.77428">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.064 0.035 0.087 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.064 0.035 0.087 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.064 0.035 0.087 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="1.6296 3.1873 0.9" quat="0.9915 0 0 0.13007">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.689 0.717 0.74 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="1.1789 3.2164 0.9" quat="0.98826 0 0 0.15276">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.728 0.49 0.222 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.728 0.49 0.222 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="3.6538 0.2085 0.9" quat="0.3381 0.00012 0.0001 -0.94111">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.841 0.193 0.202 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.841 0.193 0.202 1"/>
    </body>
    <body name="Apple_0" pos="3.5177 0.4209 0.9001" quat="0.51506 -0.04686 0.02821 0.85541">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.586 0.756 0.224 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="2.9709 0.3929 0.899" quat="0.53854 9e-05 5e-05 -0.8426">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.073 0.107 0.049 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="PepperShaker_0" pos="2.4276 3.1782 0.88" quat="0.32553 0 0 -0.94553">
      <geom name="PepperShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="PepperShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="PepperShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Plate_0" pos="3.9522 0.2402 0.9" quat="0.12631 1e-05 -3e-05 0.99199">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.929 0.923 0.925 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.929 0.923 0.925 1"/>
    </body>
    <body name="HousePlant_0" pos="2.7755 3.3088 0.892" quat="0.87471 2e-05 0 0.48464">
      <geom name="HousePlant_0_g0" type="cylinder" group="1" size="0.06 0.05" pos="0 0 0.05" rgba="0.952 0.896 0.945 1"/>
      <geom name="HousePlant_0_g1" type="sphere" group="1" size="0.09" pos="0 0 0.17" rgba="0.295 0.519 0.222 1"/>
    </body>
    <body name="Book_0" pos="3.2705 0.4627 0.9" quat="0.17904 1e-05 0 -0.98384">
      <geom name="Book_0_g0" type="box" group="1" size="0.0732 0.1022 0.0113" pos="0 0 0.0113" rgba="0.817 0.225 0.237 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.0972 0.0083" pos="0.0737 0 0.0113" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="SoapBottle_0" pos="4.0515 2.3355 0.9" quat="0.86396 0 0 -0.50356">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.902 0.54 0.123 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Fork_0" pos="2.4718 3.351 0.8863" quat="0.82046 -0.31273 0.16156 -0.4505">
      <geom name="Fork_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fork_0_g1" type="box" group="1" size="0.03 0.012 0.002" pos="0.075 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CellPhone_0" pos="2.5654 3.1229 0.88" quat="0.99715 0 0 -0.0754">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.11 0.034 0.11 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Cup_0" pos="4.1748 2.6867 0.9" quat="0.87947 8e-05 1e-05 0.47596">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.284 0.732 0.364 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="SaltShaker_0" pos="2.6819 0.3186 0.9" quat="0.61772 -7e-05 0.00015 -0.7864">
      <geom name="SaltShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="SaltShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="SaltShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="ButterKnife_0" pos="2.2756 3.2182 0.8799" quat="0.64345 0.00024 0.0002 -0.76549">
      <geom name="ButterKnife_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="ButterKnife_0_g1" type="box" group="1" size="0.05 0.009 0.002" pos="0.08 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Egg_0" pos="3.7678 3.2618 0.8998" quat="0.91561 0.00063 -0.00038 -0.40207">
      <geom name="Egg_0_g0" type="ellipsoid" group="1" size="0.03 0.022 0.022" pos="0 0 0.022" rgba="0.95 0.9 0.8 1"/>
    </body>
    <body name="DishSponge_0" pos="2.0488 2.9979 0.9" quat="0.99965 0 0 0.02628">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="Spoon_0" pos="3.1168 0.1394 0.9" quat="0.60491 -6e-05 5e-05 0.79629">
      <geom name="Spoon_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Spoon_0_g1" type="ellipsoid" group="1" size="0.03 0.018 0.004" pos="0.08 0 0.004" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="PaperTowelRoll_0" pos="2.6841 0.4892 0.9" quat="0.72712 1e-05 -1e-05 -0.68651">
      <geom name="PaperTowelRoll_0_g0" type="cylinder" group="1" size="0.06 0.11" pos="0 0 0.11" rgba="0.93 0.93 0.91 1"/>
      <geom name="PaperTowelRoll_0_g1" type="cylinder" group="1" size="0.02 0.111" pos="0 0 0.111" rgba="0.6 0.5 0.38 1"/>
      <geom name="PaperTowelRoll_0_g2" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.68 0.7 0.73 1"/>
    </body>
  </worldbody>
</mujoco>
