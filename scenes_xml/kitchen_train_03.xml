<mujoco model="kitchen_train_03">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.42 0.3 0.22" rgb2="0.38 0.27 0.2" width="64" height="64"/>
    <material name="floor" texture="floor" texrepeat="2 2" texuniform="true"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="pot" file="pot.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.05 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.45 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.9 1.9 0.05" material="floor" pos="1.75 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.9 1.9 0.05" material="wall" pos="1.75 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.225 0.05 1.25" material="wall" pos="3.55 1.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.55 0.05 1.25" material="wall" pos="3.05 2.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="2.55 2.925 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.35 0.05 1.25" material="wall" pos="1.25 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="0.4 0.05 1.25" material="wall" pos="-0.05 3.2 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.35 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.35 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.02 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="1 0.05 1.25" material="wall" pos="-0.05 0.9 1.25" euler="0 0 -1.5708"/>
    <body name="CounterTop_0" pos="0.5 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.49 0.27 0.42" pos="0 -0.03 0.46" rgba="0.395 0.302 0.2 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.49 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.5 0.3 0.02" pos="0 0 0.88" rgba="0.279 0.335 0.31 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.44 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_1" pos="1.7 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.675 0.527 0.369 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.946 0.914 0.91 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_2" pos="3.18 0.7 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_2_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.784 0.633 0.478 1"/>
      <geom name="CounterTop_2_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_2_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.883 0.868 0.79 1"/>
      <geom name="CounterTop_2_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="3 1.94 0" quat="0 0 0 -1">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.383 0.296 0.209 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.963 0.957 0.966 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="2.19 2.63 0" quat="0.70711 0 0 0.70711">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.672 0.699 0.746 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Fridge_0" pos="0.35 1.44 0" quat="0.70711 0 0 -0.70711">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.86108" pos="0 0 0.86108" rgba="0.676 0.693 0.748 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.06774" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.37773" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.77497" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="1.7 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.7 0.17 0.33" pos="0 0 0.33" rgba="0.643 0.489 0.292 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Window_0" pos="1.58 3.5 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.36 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.31 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.4 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 3 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="3.2018 0.477 0.9" quat="0.3673 0 0 -0.9301">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.918 0.965 0.921 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="1.654 0.2317 0.9" quat="0.64299 0 0 -0.76587">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.052 0.036 0.082 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.052 0.036 0.082 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.052 0.036 0.082 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="3.1806 0.9107 0.9" quat="0.05603 0 0 0.99843">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.936 0.943 0.902 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="2.1401 2.6294 0.8867" quat="0.94748 0.02142 0.01217 -0.31887">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.578 0.385 0.144 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.578 0.385 0.144 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="1.2596 0.354 0.9" quat="0.15893 -6e-05 -2e-05 0.98729">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.913 0.962 0.95 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.913 0.962 0.95 1"/>
    </body>
    <body name="Apple_0" pos="1.3142 0.166 0.9001" quat="0.98507 -0.00894 0.05396 0.16322">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.825 0.32 0.169 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="0.209 0.1944 0.899" quat="0.7674 -7e-05 8e-05 0.64116">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.807 0.232 0.188 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="Pot_0" pos="0.4852 0.3571 0.9" quat="0.64111 4e-05 3e-05 0.76745">
      <geom name="Pot_0_g0" type="mesh" group="1" pos="0 0 0" mesh="pot" rgba="0.603 0.255 0.195 1"/>
      <geom name="Pot_0_g1" type="box" group="1" size="0.04 0.012 0.008" pos="0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
      <geom name="Pot_0_g2" type="box" group="1" size="0.04 0.012 0.008" pos="-0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Bowl_0" pos="0.7497 0.2234 0.9" quat="0.8655 -1e-05 -0.00013 -0.50091">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.305 0.662 0.312 1"/>
    </body>
    <body name="Fork_0" pos="1.0941 0.2702 0.8999" quat="0.81162 0.00015 0.00021 -0.58419">
      <geom name="Fork_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fork_0_g1" type="box" group="1" size="0.03 0.012 0.002" pos="0.075 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Ladle_0" pos="2.1998 0.4774 0.8994" quat="0.06244 0.00201 -0.00024 0.99805">
      <geom name="Ladle_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.031 0.069 0.104 1"/>
      <geom name="Ladle_0_g1" type="cylinder" group="1" size="0.04 0.02" pos="0.16 0 0.02" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Potato_0" pos="2.3025 0.1634 0.8998" quat="0.24632 1e-05 -3e-05 0.96919">
      <geom name="Potato_0_g0" type="ellipsoid" group="1" size="0.055 0.035 0.03" pos="0 0 0.03" rgba="0.68 0.52 0.32 1"/>
    </body>
    <body name="Tomato_0" pos="0.1007 0.5199 0.8998" quat="0.36557 -3e-05 4e-05 0.93078">
      <geom name="Tomato_0_g0" type="ellipsoid" group="1" size="0.038 0.038 0.032" pos="0 0 0.032" rgba="0.85 0.12 0.08 1"/>
      <geom name="Tomato_0_g1" type="cylinder" group="1" size="0.01 0.003" pos="0 0 0.064" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="SoapBottle_0" pos="0.75 0.4723 0.9" quat="0.47169 0 1e-05 -0.88176">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.915 0.528 0.135 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="DishSponge_0" pos="3.2855 0.1526 0.9" quat="0.9829 0 0 0.18414">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="Spatula_1" pos="2.6497 1.8235 0.899" quat="0.81312 -6e-05 8e-05 0.5821">
      <geom name="Spatula_1_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.536 0.398 0.223 1"/>
      <geom name="Spatula_1_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
  </worldbody>
</mujoco>
