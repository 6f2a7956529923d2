<mujoco model="bedroom_test_01">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 2.15 0.05" material="floor" pos="1.875 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 2.15 0.05" material="wall" pos="1.875 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="3.8 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.16 0.05 1.25" material="wall" pos="-0.05 2.94 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.33 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.33 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.49 0.05 1.25" material="wall" pos="-0.05 0.39 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.71 2.4975 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.385 0.311 0.2 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.855 0.888 0.972 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.593 0.287 0.247 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.385 0.311 0.2 1"/>
    </body>
    <body name="SideTable_0" pos="3.515 1.5045 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.253 0.225 0.025" pos="0 0 0.617" rgba="0.392 0.287 0.206 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.296" pos="-0.223 0 0.296" rgba="0.392 0.287 0.206 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.296" pos="0.223 0 0.296" rgba="0.392 0.287 0.206 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.203 0.01 0.06" pos="0 0.195 0.532" rgba="0.668 0.495 0.302 1"/>
    </body>
    <body name="SideTable_1" pos="3.515 3.5035 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.266 0.225 0.025" pos="0 0 0.56" rgba="0.667 0.482 0.337 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2675" pos="-0.236 0 0.2675" rgba="0.667 0.482 0.337 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2675" pos="0.236 0 0.2675" rgba="0.667 0.482 0.337 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.216 0.01 0.06" pos="0 0.195 0.475" rgba="0.398 0.285 0.2 1"/>
    </body>
    <body name="Desk_0" pos="1.9041 3.69 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.623 0.3 0.025" pos="0 0 0.725" rgba="0.764 0.665 0.478 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.593 0 0.35" rgba="0.764 0.665 0.478 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.593 0 0.35" rgba="0.764 0.665 0.478 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.573 0.01 0.06" pos="0 0.27 0.64" rgba="0.741 0.669 0.485 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 2.9499 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.6295 0.25 0.40553" pos="0 0 0.40553" rgba="0.628 0.483 0.36 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.5995 0.006 0.11518" pos="0 0.253 0.13518" rgba="0.575 0.36 0.234 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.5995 0.006 0.11518" pos="0 0.253 0.40553" rgba="0.575 0.36 0.234 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.5995 0.006 0.11518" pos="0 0.253 0.67588" rgba="0.575 0.36 0.234 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.58 1.0654 0" quat="0.70711 0 0 0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.209 0.161 0.165 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="3.0086 4 1.0479" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.30229" pos="0 0.012 0.30229" rgba="0.542 0.364 0.243 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.27229" pos="0 0.026 0.30229" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="0.5419 0 1.3752" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.46362 0.015 0.24119" pos="0 0.015 0.24119" rgba="0.522 0.412 0.224 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.41362 0.003 0.19119" pos="0 0.032 0.24119" rgba="0.685 0.746 0.647 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18613 0.003 0.07647" pos="-0.12409 0.036 0.28942" rgba="0.276 0.709 0.359 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12409 0.003 0.06692" pos="0.14477 0.036 0.19295" rgba="0.604 0.301 0.668 1"/>
    </body>
    <body name="Window_0" pos="1.88 4 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.53 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.48 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.57 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.88 4 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.52 0.03 0.025" pos="0 0.07 0.63" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
    </body>
    <body name="Window_1" pos="2.275 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.555 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.505 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.595 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.275 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.545 0.03 0.025" pos="0 0.07 0.63" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.68 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.3673 2.4901 0.5197" quat="0.65831 0.00015 -4e-05 0.75275">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.927 0.949 0.955 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.927 0.949 0.955 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.7341 3.7246 0.7497" quat="0.9996 -2e-05 -1e-05 0.02825">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.793 0.687 0.357 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.793 0.687 0.357 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.277 0.482 0.43 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.3494 3.3436 0.8108" quat="0.13738 -1e-05 -6e-05 0.99052">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.99 0.714 0.167 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.2105 3.5552 0.7497" quat="0.9822 0 0 -0.18783">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.264 0.682 0.312 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Box_0" pos="0.21 2.9973 0.8108" quat="0.67746 0 0 0.73556">
      <geom name="Box_0_g0" type="box" group="1" size="0.1649 0.125 0.1085" pos="0 0 0.1085" rgba="0.791 0.68 0.417 1"/>
    </body>
    <body name="Laptop_0" pos="3.5706 1.4569 0.6417" quat="0.68712 4e-05 -4e-05 -0.72654">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.678 0.719 0.762 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.678 0.719 0.762 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Watch_0" pos="3.4967 2.0751 0.5197" quat="0.82339 0 0 -0.56748">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.036 0.061 0.11 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Bowl_0" pos="3.4316 3.3565 0.5847" quat="0.70464 -3e-05 -7e-05 -0.70956">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.866 0.533 0.112 1"/>
    </body>
    <body name="Mug_0" pos="1.4806 3.7867 0.7497" quat="0.32391 -4e-05 5e-05 0.94609">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.939 0.736 0.184 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.939 0.736 0.184 1"/>
    </body>
    <body name="Book_0" pos="3.4486 3.5993 0.5847" quat="0.98979 0 0 -0.14256">
      <geom name="Book_0_g0" type="box" group="1" size="0.0991 0.1128 0.0103" pos="0 0 0.0103" rgba="0.347 0.382 0.615 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1078 0.0073" pos="0.0996 0 0.0103" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Candle_0" pos="0.4374 2.8007 0.8108" quat="0.30965 5e-05 -1e-05 -0.95085">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.934 0.797 0.482 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Pen_0" pos="1.4592 3.6084 0.7497" quat="0.97775 0 0 -0.20975">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.108 0.164 0.663 1"/>
    </body>
    <body name="CreditCard_0" pos="0.1614 3.5069 0.8108" quat="0.98231 0 0 -0.18726">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.929 0.466 0.127 1"/>
    </body>
    <body name="TeddyBear_0" pos="0.187 2.6002 0.8107" quat="0.02432 0 0 -0.9997">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.901 0.898 0.845 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.901 0.898 0.845 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.901 0.898 0.845 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.901 0.898 0.845 1"/>
    </body>
    <body name="Dumbbell_0" pos="3.2362 2.9559 0.5197" quat="0.45647 0 0 -0.88974">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cloth_0" pos="2.1839 3.8031 0.7497" quat="0.623 0 0 -0.78223">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1201 0.1141 0.0044" pos="0 0 0.0044" rgba="0.633 0.289 0.273 1"/>
    </body>
    <body name="AlarmClock_1" pos="0.3448 2.6651 0.8108" quat="0.39579 -3e-05 -6e-05 0.91834">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.23 0.545 0.851 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
