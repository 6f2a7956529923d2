<mujoco model="bedroom_train_14">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 0.9 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.1 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 1.65 0.05" material="floor" pos="2.25 1.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 1.65 0.05" material="wall" pos="2.25 1.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="4.55 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.63 0.05 1.25" material="wall" pos="3.97 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.89 3.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.89 3.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="2.56 2.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.27 0.05 1.25" material="wall" pos="1.17 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.6 0.05 1.25" material="wall" pos="-0.05 1.5 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.4143 1.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.667 0.54 0.318 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.877 0.87 0.931 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.367 0.378 0.59 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.667 0.54 0.318 1"/>
    </body>
    <body name="SideTable_0" pos="0.3283 2.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.246 0.225 0.025" pos="0 0 0.6" rgba="0.765 0.655 0.475 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2875" pos="-0.216 0 0.2875" rgba="0.765 0.655 0.475 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2875" pos="0.216 0 0.2875" rgba="0.765 0.655 0.475 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.196 0.01 0.06" pos="0 0.195 0.515" rgba="0.805 0.687 0.525 1"/>
    </body>
    <body name="Desk_0" pos="3.746 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.581 0.3 0.025" pos="0 0 0.725" rgba="0.381 0.319 0.168 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.551 0 0.35" rgba="0.381 0.319 0.168 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.551 0 0.35" rgba="0.381 0.319 0.168 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.531 0.01 0.06" pos="0 0.27 0.64" rgba="0.814 0.691 0.524 1"/>
    </body>
    <body name="Chair_0" pos="3.746 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.418 0.312 0.161 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.418 0.312 0.161 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.418 0.312 0.161 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.418 0.312 0.161 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.418 0.312 0.161 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.418 0.312 0.161 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.1319 2.85 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.891 0.851 0.783 1"/>
    </body>
    <body name="Mirror_0" pos="3.1107 0 1.088" quat="1 0 0 0">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.35619" pos="0 0.012 0.35619" rgba="0.705 0.686 0.712 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.32619" pos="0 0.026 0.35619" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="0 1.82 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.56 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.51 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.6 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.82 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.55 0.03 0.025" pos="0 0.07 0.63" rgba="0.911 0.946 0.902 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.53 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.911 0.946 0.902 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.53 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.911 0.946 0.902 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.53 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.911 0.946 0.902 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.53 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.911 0.946 0.902 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.53 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.911 0.946 0.902 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.53 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.911 0.946 0.902 1"/>
    </body>
    <body name="Window_1" pos="2.26 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.44 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.39 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.48 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.26 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.43 0.03 0.025" pos="0 0.07 0.63" rgba="0.923 0.911 0.919 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.41 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.923 0.911 0.919 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.41 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.923 0.911 0.919 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.41 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.923 0.911 0.919 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.41 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.923 0.911 0.919 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.41 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.923 0.911 0.919 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.41 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.923 0.911 0.919 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.24 3 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.2847 2.6343 0.5197" quat="0.07406 0.00014 4e-05 -0.99725">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.744 0.7 0.505 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.744 0.7 0.505 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.4653 0.3688 0.7497" quat="0.35069 0 0 0.93649">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.768 0.686 0.362 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.768 0.686 0.362 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.949 0.911 0.928 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.8726 0.248 0.7497" quat="0.02088 0 6e-05 -0.99978">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.934 0.49 0.157 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.3413 2.841 0.6247" quat="0.75072 0 0 0.66062">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.927 0.515 0.136 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Book_0" pos="1.8085 2.5699 0.5197" quat="0.83168 0 0 -0.55525">
      <geom name="Book_0_g0" type="box" group="1" size="0.0897 0.1116 0.0181" pos="0 0 0.0181" rgba="0.918 0.517 0.147 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1066 0.0151" pos="0.0902 0 0.0181" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TeddyBear_0" pos="4.0427 0.1371 0.7497" quat="0.64787 0 0 0.76175">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.884 0.906 0.881 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.884 0.906 0.881 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.884 0.906 0.881 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.884 0.906 0.881 1"/>
    </body>
    <body name="Mug_0" pos="3.7072 0.1383 0.7497" quat="0.24241 5e-05 5e-05 -0.97017">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.571 0.31 0.715 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.571 0.31 0.715 1"/>
    </body>
    <body name="TissueBox_0" pos="0.8361 2.5938 0.5197" quat="0.61138 0 0 -0.79133">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0514" pos="0 0 0.0514" rgba="0.912 0.917 0.926 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1028" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Watch_0" pos="1.8254 2.8098 0.5197" quat="0.36871 0 0 0.92954">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.712 0.695 0.764 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pencil_0" pos="1.8276 2.3857 0.5197" quat="0.00624 0 0 0.99998">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.959 0.805 0.169 1"/>
    </body>
    <body name="KeyChain_0" pos="3.302 0.0595 0.7497" quat="0.73116 -2e-05 -4e-05 0.6822">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="DeskLamp_1" pos="4.0881 0.4279 0.7497" quat="0.75893 -1e-05 -2e-05 0.65117">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.779 0.701 0.378 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.779 0.701 0.378 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.913 0.933 0.916 1"/>
    </body>
    <body name="AlarmClock_1" pos="3.2464 0.5172 0.7497" quat="0.70068 -4e-05 -5e-05 0.71348">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.93 0.777 0.184 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="3.7452 0.3976 0.7497" quat="0.46876 0 0 0.88332">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.328 0.709 0.371 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
