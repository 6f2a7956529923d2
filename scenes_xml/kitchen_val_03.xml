<mujoco model="kitchen_val_03">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.025 0.05" material="floor" pos="2 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.025 0.05" material="wall" pos="2 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.24 0.05 1.25" material="wall" pos="0.14 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="0.83 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="0.83 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="1.16 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.41 0.05 1.25" material="wall" pos="2.69 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.05 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Sink_0" pos="1.85 0.31 0" quat="1 0 0 0">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.683 0.468 0.318 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.284 0.327 0.367 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_0" pos="3.05 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.45 0.312 0.139 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.331 0.301 0.354 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_1" pos="3.68 1.05 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.39 0.27 0.42" pos="0 -0.03 0.46" rgba="0.406 0.247 0.154 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.39 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.4 0.3 0.02" pos="0 0 0.88" rgba="0.821 0.881 0.828 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.34 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="3.69 1.83 0" quat="0.70711 0 0 0.70711">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.915 0.925 0.894 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CounterTop_2" pos="3.68 2.96 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_2_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.768 0.625 0.499 1"/>
      <geom name="CounterTop_2_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_2_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.32 0.305 0.302 1"/>
      <geom name="CounterTop_2_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Fridge_0" pos="2.09 3.4 0" quat="0 0 0 -1">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.94464" pos="0 0 0.94464" rgba="0.917 0.944 0.927 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.17135" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.51142" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.85017" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="1.85 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.749 0.688 0.504 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_1" pos="3.05 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_1_g0" type="box" group="1" size="0.7 0.17 0.33" pos="0 0 0.33" rgba="0.802 0.62 0.505 1"/>
      <geom name="Cabinet_1_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_1_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_1_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_2" pos="4 1.05 1.45" quat="0.70711 0 0 0.70711">
      <geom name="Cabinet_2_g0" type="box" group="1" size="0.4 0.17 0.33" pos="0 0 0.33" rgba="0.45 0.319 0.13 1"/>
      <geom name="Cabinet_2_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_2_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_2_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 2.5041 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.678 0.676 0.744 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="0 2.5151 1.5297" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.394 0.295 0.131 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.915 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.405 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.355 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.445 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="4 2.14 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.43 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.38 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.47 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.18 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="3.6892 1.078 0.9" quat="0.98736 0 0 0.15849">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.891 0.965 0.933 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="2.9858 0.2917 0.9" quat="0.9988 -1e-05 0 0.04891">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.056 0.074 0.094 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.056 0.074 0.094 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.056 0.074 0.094 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="3.6597 2.5676 0.9" quat="0.74934 0 0 -0.66218">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.185 0.187 0.181 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="3.7086 1.6438 0.892" quat="0.68316 5e-05 -1e-05 0.73027">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.708 0.5 0.18 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.708 0.5 0.18 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="3.4409 0.3531 0.9" quat="0.98543 -2e-05 7e-05 0.17008">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.147 0.162 0.196 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.147 0.162 0.196 1"/>
    </body>
    <body name="Apple_0" pos="3.5775 0.7476 0.9001" quat="0.96608 0.01382 0.05292 -0.25238">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.844 0.324 0.133 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="2.5978 0.2131 0.899" quat="0.97368 -2e-05 0.0001 0.22792">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.837 0.195 0.22 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="DishSponge_0" pos="3.7859 3.3789 0.9" quat="0.83343 0 0 -0.55263">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="CellPhone_0" pos="3.538 3.2719 0.9" quat="0.86863 0 0 0.49546">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.929 0.963 0.885 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Bowl_0" pos="3.613 3.025 0.9" quat="0.22187 -0.00011 -8e-05 -0.97508">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.947 0.754 0.217 1"/>
    </body>
    <body name="PaperTowelRoll_0" pos="3.5551 1.9724 0.892" quat="0.01407 -1e-05 -2e-05 0.9999">
      <geom name="PaperTowelRoll_0_g0" type="cylinder" group="1" size="0.06 0.11" pos="0 0 0.11" rgba="0.93 0.93 0.91 1"/>
      <geom name="PaperTowelRoll_0_g1" type="cylinder" group="1" size="0.02 0.111" pos="0 0 0.111" rgba="0.6 0.5 0.38 1"/>
      <geom name="PaperTowelRoll_0_g2" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="SoapBottle_0" pos="2.5287 0.5113 0.9" quat="0.97941 -1e-05 0 -0.20187">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.903 0.539 0.159 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Spoon_0" pos="3.5189 1.7724 0.88" quat="0.87485 -4e-05 7e-05 0.4844">
      <geom name="Spoon_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Spoon_0_g1" type="ellipsoid" group="1" size="0.03 0.018 0.004" pos="0.08 0 0.004" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="PepperShaker_0" pos="3.7334 2.0171 0.8919" quat="0.50047 0.00219 -0.00166 -0.86575">
      <geom name="PepperShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="PepperShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="PepperShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Egg_0" pos="3.3422 0.3352 0.8999" quat="0.99903 -0.02778 -0.0017 0.03425">
      <geom name="Egg_0_g0" type="ellipsoid" group="1" size="0.03 0.022 0.022" pos="0 0 0.022" rgba="0.95 0.9 0.8 1"/>
    </body>
    <body name="Cup_0" pos="0.035 2.6798 1.5597" quat="0.5158 -1e-05 -9e-05 0.85671">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.298 0.74 0.387 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Spatula_1" pos="3.7282 3.5785 0.899" quat="0.99988 0 0.0001 0.01548">
      <geom name="Spatula_1_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.576 0.376 0.218 1"/>
      <geom name="Spatula_1_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
  </worldbody>
</mujoco>
