<mujoco model="bedroom_test_00">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.025 0.05" material="floor" pos="2.125 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.025 0.05" material="wall" pos="2.125 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.3 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.45 0.05 1.25" material="wall" pos="-0.05 3.4 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.5 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.5 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.17 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.075 0.05 1.25" material="wall" pos="-0.05 0.975 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.21 2.9601 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.808 0.654 0.493 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.929 0.938 0.893 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.34 0.282 0.325 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.808 0.654 0.493 1"/>
    </body>
    <body name="SideTable_0" pos="4.015 1.9481 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.272 0.225 0.025" pos="0 0 0.619" rgba="0.401 0.241 0.172 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.297" pos="-0.242 0 0.297" rgba="0.401 0.241 0.172 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.297" pos="0.242 0 0.297" rgba="0.401 0.241 0.172 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.222 0.01 0.06" pos="0 0.195 0.534" rgba="0.532 0.354 0.25 1"/>
    </body>
    <body name="Desk_0" pos="3.94 1.0515 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.516 0.3 0.025" pos="0 0 0.725" rgba="0.665 0.508 0.352 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.486 0 0.35" rgba="0.665 0.508 0.352 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.486 0 0.35" rgba="0.665 0.508 0.352 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.466 0.01 0.06" pos="0 0.27 0.64" rgba="0.409 0.289 0.171 1"/>
    </body>
    <body name="Chair_0" pos="3.52 1.0515 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.68 0.499 0.343 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.68 0.499 0.343 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.68 0.499 0.343 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.68 0.499 0.343 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.68 0.499 0.343 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.68 0.499 0.343 1"/>
    </body>
    <body name="Dresser_0" pos="2.7288 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.62548 0.25 0.41196" pos="0 0 0.41196" rgba="0.396 0.258 0.16 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.59548 0.006 0.11732" pos="0 0.253 0.13732" rgba="0.79 0.648 0.479 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.59548 0.006 0.11732" pos="0 0.253 0.41196" rgba="0.79 0.648 0.479 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.59548 0.006 0.11732" pos="0 0.253 0.6866" rgba="0.79 0.648 0.479 1"/>
    </body>
    <body name="LaundryHamper_0" pos="1.6982 0.24 0" quat="1 0 0 0">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.719 0.657 0.423 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="4.25 2.0608 1.1177" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.752 0.647 0.479 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="4.25 2.9514 1.1598" quat="0.70711 0 0 0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.32428" pos="0 0.012 0.32428" rgba="0.65 0.711 0.698 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.29428" pos="0 0.026 0.32428" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="0 0.6031 1.2739" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.44679 0.015 0.33204" pos="0 0.015 0.33204" rgba="0.668 0.505 0.322 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.39679 0.003 0.28204" pos="0 0.032 0.33204" rgba="0.659 0.211 0.193 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17855 0.003 0.11282" pos="-0.11904 0.036 0.39845" rgba="0.333 0.693 0.374 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11904 0.003 0.09872" pos="0.13888 0.036 0.26564" rgba="0.225 0.536 0.82 1"/>
    </body>
    <body name="Window_0" pos="1.94 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.37 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.32 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.41 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.94 3.75 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.36 0.03 0.025" pos="0 0.07 0.63" rgba="0.924 0.923 0.927 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.924 0.923 0.927 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.924 0.923 0.927 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.924 0.923 0.927 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.924 0.923 0.927 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.924 0.923 0.927 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.34 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.924 0.923 0.927 1"/>
    </body>
    <body name="Window_1" pos="2.905 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.605 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.555 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.645 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.905 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.595 0.03 0.025" pos="0 0.07 0.63" rgba="0.856 0.814 0.711 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.575 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.856 0.814 0.711 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.575 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.856 0.814 0.711 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.575 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.856 0.814 0.711 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.575 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.856 0.814 0.711 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.575 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.856 0.814 0.711 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.575 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.856 0.814 0.711 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.85 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.8911 2.7129 0.5198" quat="0.65472 0.00032 7e-05 0.75587">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.731 0.653 0.554 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.731 0.653 0.554 1"/>
    </body>
    <body name="DeskLamp_0" pos="4.0301 1.2494 0.75" quat="0.09399 -1e-05 2e-05 -0.99557">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.783 0.669 0.323 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.783 0.669 0.323 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.321 0.432 0.372 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.3771 0.3994 0.8239" quat="0.21371 -2e-05 0.00011 -0.9769">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.86 0.54 0.161 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="TennisRacket_0" pos="2.8692 0.2643 0.8239" quat="0.95972 0.0001 0.00034 -0.28094">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="KeyChain_0" pos="3.8561 1.1024 0.75" quat="0.4937 1e-05 -4e-05 0.86963">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Book_0" pos="3.7939 3.2374 0.52" quat="0.53054 -1e-05 1e-05 0.84766">
      <geom name="Book_0_g0" type="box" group="1" size="0.0705 0.129 0.0157" pos="0 0 0.0157" rgba="0.977 0.764 0.216 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.124 0.0127" pos="0.071 0 0.0157" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="TeddyBear_0" pos="3.9159 0.7985 0.827" quat="0.51935 0.54853 -0.48773 -0.43761">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.893 0.934 0.915 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.893 0.934 0.915 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.893 0.934 0.915 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.893 0.934 0.915 1"/>
    </body>
    <body name="BasketBall_0" pos="4.0416 1.9895 0.6438" quat="0.5037 0 0 0.86388">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Mug_0" pos="2.3637 0.2191 0.8239" quat="0.43871 0.00012 0.00012 -0.89863">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.873 0.527 0.176 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.873 0.527 0.176 1"/>
    </body>
    <body name="Candle_0" pos="3.8386 3.4309 0.52" quat="1 0 0 0.00202">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.824 0.196 0.19 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Watch_0" pos="4.0837 0.7859 0.75" quat="0.13729 0 0 -0.99053">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.031 0.094 0.052 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pen_0" pos="3.7791 1.2721 0.75" quat="0.58429 0 0 -0.81155">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.774 0.126 0.134 1"/>
    </body>
    <body name="CD_1" pos="4.0421 1.0181 0.75" quat="0.89498 0 0 -0.4461">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.187 0.528 0.834 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
