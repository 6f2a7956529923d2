<mujoco model="kitchen_test_03">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.55 0.42 0.3" rgb2="0.5 0.38 0.27" width="64" height="64"/>
    <material name="floor" texture="floor" texrepeat="2 2" texuniform="true"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="pot" file="pot.obj"/>
    <mesh name="wine_bottle" file="wine_bottle.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 0.9 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.1 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 1.65 0.05" material="floor" pos="1.875 1.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 1.65 0.05" material="wall" pos="1.875 1.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="3.8 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.32 0.05 1.25" material="wall" pos="-0.05 2.78 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.01 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.01 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.68 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.83 0.05 1.25" material="wall" pos="-0.05 0.73 1.25" euler="0 0 -1.5708"/>
    <body name="Fridge_0" pos="0.36 0.35 0" quat="1 0 0 0">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.85515" pos="0 0 0.85515" rgba="0.86 0.863 0.823 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.06038" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.36824" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.76963" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="1.17 0.31 0" quat="1 0 0 0">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.451 0.29 0.145 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.645 0.569 0.525 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_0" pos="2.32 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.571 0.374 0.229 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.596 0.598 0.531 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="3.44 0.38 0" quat="0.70711 0 0 0.70711">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.188 0.196 0.209 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CounterTop_1" pos="3.43 1.41 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.797 0.629 0.474 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.65 0.557 0.516 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_2" pos="3.1 2.68 0" quat="0 0 0 -1">
      <geom name="CounterTop_2_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.432 0.311 0.198 1"/>
      <geom name="CounterTop_2_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_2_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.895 0.87 0.817 1"/>
      <geom name="CounterTop_2_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="1.17 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.748 0.663 0.522 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_1" pos="2.32 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_1_g0" type="box" group="1" size="0.7 0.17 0.33" pos="0 0 0.33" rgba="0.626 0.534 0.335 1"/>
      <geom name="Cabinet_1_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_1_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_1_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_2" pos="3.1 3 1.45" quat="0 0 0 -1">
      <geom name="Cabinet_2_g0" type="box" group="1" size="0.6 0.17 0.33" pos="0 0 0.33" rgba="0.429 0.304 0.18 1"/>
      <geom name="Cabinet_2_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_2_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_2_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Window_0" pos="3.75 1.1 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.57 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.52 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.61 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.36 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="2.2221 0.4327 0.9" quat="0.27821 0 0 -0.96052">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.754 0.192 0.229 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="3.0263 2.6691 0.9" quat="0.27376 0 1e-05 -0.9618">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.89 0.919 0.872 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.89 0.919 0.872 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.89 0.919 0.872 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="3.4375 1.2207 0.9" quat="0.72984 0 0 -0.68361">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.92 0.919 0.892 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="3.2942 2.7759 0.9" quat="0.67905 0 0 -0.73409">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.599 0.359 0.143 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.599 0.359 0.143 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="3.5503 0.4977 0.8919" quat="0.66751 0.00054 0.00038 -0.7446">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.953 0.761 0.174 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.953 0.761 0.174 1"/>
    </body>
    <body name="Apple_0" pos="1.5084 0.4536 0.9001" quat="0.23354 -0.05318 0.01279 0.97081">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.815 0.289 0.162 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="2.5054 0.2025 0.899" quat="0.91852 -4e-05 9e-05 0.39537">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.824 0.22 0.208 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="PaperTowelRoll_0" pos="3.5311 2.596 0.9" quat="0.66552 1e-05 1e-05 0.74638">
      <geom name="PaperTowelRoll_0_g0" type="cylinder" group="1" size="0.06 0.11" pos="0 0 0.11" rgba="0.93 0.93 0.91 1"/>
      <geom name="PaperTowelRoll_0_g1" type="cylinder" group="1" size="0.02 0.111" pos="0 0 0.111" rgba="0.6 0.5 0.38 1"/>
      <geom name="PaperTowelRoll_0_g2" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Bottle_0" pos="3.4314 0.4186 0.88" quat="0.95624 0.00026 -0.0001 0.29259">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.951 0.924 0.889 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.291 0.66 0.343 1"/>
    </body>
    <body name="Cup_0" pos="2.7206 0.401 0.9" quat="0.15182 2e-05 -6e-05 0.98841">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.838 0.19 0.202 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="SoapBottle_0" pos="3.6259 0.1556 0.8919" quat="0.80887 0.00132 0.00039 0.58799">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.867 0.534 0.15 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="SaltShaker_0" pos="3.2663 0.4663 0.8999" quat="0.4696 0.65938 0.2412 -0.53528">
      <geom name="SaltShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="SaltShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="SaltShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pot_0" pos="3.4109 1.8092 0.9" quat="0.97528 4e-05 -2e-05 -0.22096">
      <geom name="Pot_0_g0" type="mesh" group="1" pos="0 0 0" mesh="pot" rgba="0.562 0.283 0.186 1"/>
      <geom name="Pot_0_g1" type="box" group="1" size="0.04 0.012 0.008" pos="0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
      <geom name="Pot_0_g2" type="box" group="1" size="0.04 0.012 0.008" pos="-0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="WineBottle_0" pos="0.8144 0.3883 0.9" quat="0.1981 0 0 -0.98018">
      <geom name="WineBottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="wine_bottle" rgba="0.313 0.089 0.134 1"/>
      <geom name="WineBottle_0_g1" type="cylinder" group="1" size="0.038 0.04" pos="0 0 0.12" rgba="0.92 0.88 0.75 1"/>
    </body>
    <body name="Pan_0" pos="1.8535 0.287 0.9" quat="0.67844 -1e-05 0 0.73466">
      <geom name="Pan_0_g0" type="cylinder" group="1" size="0.12 0.022" pos="0 0 0.022" rgba="0.706 0.71 0.76 1"/>
      <geom name="Pan_0_g1" type="cylinder" group="1" size="0.108 0.001" pos="0 0 0.0445" rgba="0.18 0.18 0.2 1"/>
      <geom name="Pan_0_g2" type="box" group="1" size="0.09 0.012 0.008" pos="0.2 0 0.035" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Spoon_0" pos="1.5221 0.1601 0.9" quat="0.14722 -8e-05 1e-05 0.9891">
      <geom name="Spoon_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Spoon_0_g1" type="ellipsoid" group="1" size="0.03 0.018 0.004" pos="0.08 0 0.004" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Lettuce_0" pos="3.4375 0.2036 0.8882" quat="0.93732 -0.23157 -0.04526 -0.25644">
      <geom name="Lettuce_0_g0" type="sphere" group="1" size="0.075" pos="0 0 0.075" rgba="0.45 0.72 0.3 1"/>
      <geom name="Lettuce_0_g1" type="ellipsoid" group="1" size="0.085 0.085 0.05" pos="0 0 0.06" rgba="0.3 0.6 0.22 1"/>
    </body>
    <body name="PepperShaker_0" pos="2.777 2.5023 0.9" quat="0.13285 0 0 -0.99114">
      <geom name="PepperShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="PepperShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="PepperShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Potato_0" pos="0.8558 0.2415 0.8998" quat="0.8634 0.00138 0.00067 0.50452">
      <geom name="Potato_0_g0" type="ellipsoid" group="1" size="0.055 0.035 0.03" pos="0 0 0.03" rgba="0.68 0.52 0.32 1"/>
    </body>
    <body name="ButterKnife_0" pos="2.1144 0.2114 0.8999" quat="0.98414 6e-05 0.00031 -0.17739">
      <geom name="ButterKnife_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="ButterKnife_0_g1" type="box" group="1" size="0.05 0.009 0.002" pos="0.08 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
  </worldbody>
</mujoco>
