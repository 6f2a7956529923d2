<mujoco model="bedroom_train_10">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.9 0.88 0.84 1"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 1.9 0.05" material="floor" pos="2 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 1.9 0.05" material="wall" pos="2 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.36 0.05 1.25" material="wall" pos="4.05 0.26 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.05 1.07 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.03 1.07 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.985 1.4 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.29 0.05 1.25" material="wall" pos="4.05 1.81 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.55 0.05 1.25" material="wall" pos="3.55 2.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.05 2.8 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.96 2.7314 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.673 0.487 0.336 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.896 0.918 0.908 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.726 0.649 0.588 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.673 0.487 0.336 1"/>
    </body>
    <body name="Desk_0" pos="2.2504 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.507 0.3 0.025" pos="0 0 0.725" rgba="0.394 0.254 0.201 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.477 0 0.35" rgba="0.394 0.254 0.201 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.477 0 0.35" rgba="0.394 0.254 0.201 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.457 0.01 0.06" pos="0 0.27 0.64" rgba="0.42 0.308 0.13 1"/>
    </body>
    <body name="Chair_0" pos="2.2504 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.552 0.384 0.256 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.552 0.384 0.256 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.552 0.384 0.256 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.552 0.384 0.256 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.552 0.384 0.256 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.552 0.384 0.256 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 1.6228 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.53493 0.25 0.4581" pos="0 0 0.4581" rgba="0.547 0.379 0.236 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.50493 0.006 0.1327" pos="0 0.253 0.1527" rgba="0.565 0.374 0.221 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.50493 0.006 0.1327" pos="0 0.253 0.4581" rgba="0.565 0.374 0.221 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.50493 0.006 0.1327" pos="0 0.253 0.76351" rgba="0.565 0.374 0.221 1"/>
    </body>
    <body name="Mirror_0" pos="0 2.519 1.1959" quat="0.70711 0 0 -0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.35558" pos="0 0.012 0.35558" rgba="0.525 0.355 0.244 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.32558" pos="0 0.026 0.35558" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="3.5654 0 1.4996" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.33963 0.015 0.29037" pos="0 0.015 0.29037" rgba="0.745 0.695 0.528 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.28963 0.003 0.24037" pos="0 0.032 0.29037" rgba="0.322 0.458 0.665 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13033 0.003 0.09615" pos="-0.08689 0.036 0.34844" rgba="0.226 0.512 0.824 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08689 0.003 0.08413" pos="0.10137 0.036 0.2323" rgba="0.877 0.174 0.205 1"/>
    </body>
    <body name="Window_0" pos="1.085 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.385 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.335 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.425 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.085 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.375 0.03 0.025" pos="0 0.07 0.63" rgba="0.838 0.782 0.702 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.838 0.782 0.702 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.838 0.782 0.702 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.838 0.782 0.702 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.838 0.782 0.702 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.838 0.782 0.702 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.838 0.782 0.702 1"/>
    </body>
    <body name="Window_1" pos="1.79 3.5 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.5 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.45 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.54 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="1.79 3.5 1.37" quat="0 0 0 -1">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.49 0.03 0.025" pos="0 0.07 0.63" rgba="0.92 0.931 0.891 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.47 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.92 0.931 0.891 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.47 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.92 0.931 0.891 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.47 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.92 0.931 0.891 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.47 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.92 0.931 0.891 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.47 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.92 0.931 0.891 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.47 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.92 0.931 0.891 1"/>
    </body>
    <body name="LightSwitch_0" pos="4 1.72 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="2.6106 2.5911 0.5197" quat="0.70473 0.00043 -1e-05 0.70948">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.759 0.68 0.508 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.759 0.68 0.508 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.5799 0.2033 0.7497" quat="0.99918 0 0 0.04058">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.672 0.726 0.767 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.672 0.726 0.767 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.968 0.9 0.8 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.1558 1.6096 0.9159" quat="0.38855 -2e-05 6e-05 -0.92143">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.933 0.757 0.162 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.263 0.3403 0.7497" quat="0.77763 0 0 -0.62872">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.594 0.299 0.713 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Dumbbell_0" pos="2.5598 3.1095 0.5197" quat="0.46883 0 0 -0.88329">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Box_0" pos="1.9483 0.2885 0.7497" quat="0.71992 0 0 -0.69406">
      <geom name="Box_0_g0" type="box" group="1" size="0.1384 0.1076 0.0964" pos="0 0 0.0964" rgba="0.766 0.618 0.438 1"/>
    </body>
    <body name="Pen_0" pos="0.4012 1.4303 0.9159" quat="0.90654 0 0 0.42212">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.793 0.11 0.124 1"/>
    </body>
    <body name="CreditCard_0" pos="0.3353 2.0031 0.9159" quat="0.99389 0 0 0.11041">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.94 0.52 0.176 1"/>
    </body>
    <body name="Watch_0" pos="2.4298 0.1569 0.7497" quat="0.12674 0 0 0.99194">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.7 0.701 0.702 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="2.7567 2.1932 0.5197" quat="0.15334 -2e-05 3e-05 -0.98817">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Vase_0" pos="0.1685 1.27 0.9159" quat="0.92134 1e-05 1e-05 -0.38876">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.284 0.728 0.37 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.224 0.532 0.889 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.564 0.295 0.708 1"/>
    </body>
    <body name="DeskLamp_1" pos="0.1846 1.8153 0.9159" quat="0.5762 0 -1e-05 -0.81731">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.779 0.661 0.32 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.779 0.661 0.32 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.947 0.939 0.756 1"/>
    </body>
    <body name="AlarmClock_1" pos="0.4089 1.7172 0.9159" quat="0.93849 -6e-05 -2e-05 0.3453">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.942 0.751 0.236 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="2.2655 0.1406 0.7497" quat="0.44681 0 0 -0.89463">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.334 0.67 0.323 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
