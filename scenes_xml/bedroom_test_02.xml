<mujoco model="bedroom_test_02">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.62 0.55 0.45 1"/>
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 2.025 0.05" material="floor" pos="1.875 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 2.025 0.05" material="wall" pos="1.875 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="3.8 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.375 0.05 1.25" material="wall" pos="-0.05 3.475 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.65 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.65 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.32 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.15 0.05 1.25" material="wall" pos="-0.05 1.05 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="0.7883 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.518 0.352 0.217 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.864 0.902 0.953 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.307 0.287 0.364 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.518 0.352 0.217 1"/>
    </body>
    <body name="SideTable_0" pos="1.8023 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.274 0.225 0.025" pos="0 0 0.57" rgba="0.571 0.36 0.212 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2725" pos="-0.244 0 0.2725" rgba="0.571 0.36 0.212 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2725" pos="0.244 0 0.2725" rgba="0.571 0.36 0.212 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.224 0.01 0.06" pos="0 0.195 0.485" rgba="0.454 0.267 0.17 1"/>
    </body>
    <body name="Desk_0" pos="2.0035 3.44 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.645 0.3 0.025" pos="0 0 0.725" rgba="0.667 0.525 0.312 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.615 0 0.35" rgba="0.667 0.525 0.312 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.615 0 0.35" rgba="0.667 0.525 0.312 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.595 0.01 0.06" pos="0 0.27 0.64" rgba="0.536 0.407 0.24 1"/>
    </body>
    <body name="Chair_0" pos="2.0035 3.02 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.809 0.63 0.48 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.809 0.63 0.48 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.809 0.63 0.48 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.809 0.63 0.48 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.809 0.63 0.48 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.809 0.63 0.48 1"/>
    </body>
    <body name="Dresser_0" pos="3.49 2.9079 0" quat="0.70711 0 0 0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.58338 0.25 0.40549" pos="0 0 0.40549" rgba="0.676 0.519 0.317 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.55338 0.006 0.11516" pos="0 0.253 0.13516" rgba="0.583 0.4 0.251 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.55338 0.006 0.11516" pos="0 0.253 0.40549" rgba="0.583 0.4 0.251 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.55338 0.006 0.11516" pos="0 0.253 0.67582" rgba="0.583 0.4 0.251 1"/>
    </body>
    <body name="LaundryHamper_0" pos="2.9177 3.51 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.898 0.934 0.855 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="2.0434 3.75 1.4798" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.535 0.389 0.209 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.19 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.55 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.5 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.59 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="2.19 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.54 0.03 0.025" pos="0 0.07 0.63" rgba="0.941 0.911 0.917 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.941 0.911 0.917 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.941 0.911 0.917 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.941 0.911 0.917 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.941 0.911 0.917 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.941 0.911 0.917 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.52 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.941 0.911 0.917 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 2 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.9093 0.3716 0.5198" quat="0.99599 0.00016 4e-05 -0.08952">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.694 0.668 0.584 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.694 0.668 0.584 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.9889 3.5261 0.75" quat="0.12745 1e-05 3e-05 0.99185">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.642 0.725 0.71 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.642 0.725 0.71 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.944 0.905 0.784 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.2881 3.4987 0.75" quat="0.97871 -0.00011 2e-05 -0.20524">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.884 0.169 0.215 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.4374 0.3588 0.52" quat="0.56889 0 0 -0.82241">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.167 0.545 0.858 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="TennisRacket_0" pos="3.4896 2.9043 0.811" quat="0.87743 -0.00016 0.00032 0.47971">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Pen_0" pos="1.7032 3.6147 0.75" quat="0.88767 0 0 0.46047">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.039 0.05 0.101 1"/>
    </body>
    <body name="Dumbbell_0" pos="1.9297 0.2221 0.595" quat="0.14658 0 0 0.9892">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Book_0" pos="2.2396 3.7206 1.5109" quat="0.70711 0.00066 -0.00066 0.70711">
      <geom name="Book_0_g0" type="box" group="1" size="0.0807 0.1109 0.0231" pos="0 0 0.0231" rgba="0.584 0.486 0.626 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1059 0.0201" pos="0.0812 0 0.0231" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Cloth_0" pos="1.5921 3.3902 0.75" quat="0.99997 0 0 0.00765">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.164 0.1419 0.0065" pos="0 0 0.0065" rgba="0.404 0.496 0.431 1"/>
    </body>
    <body name="TissueBox_0" pos="3.539 3.3306 0.8109" quat="0.11575 0 0 0.99328">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0533" pos="0 0 0.0533" rgba="0.969 0.907 0.926 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1066" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="0.4088 0.2314 0.52" quat="0.98879 8e-05 -4e-05 -0.14933">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Candle_0" pos="1.6007 0.2751 0.595" quat="0.97837 -8e-05 -6e-05 0.20686">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.934 0.953 0.828 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="AlarmClock_1" pos="1.9018 3.725 1.5098" quat="0.0004 0 0.00011 -1">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.892 0.516 0.116 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="2.5161 3.3173 0.75" quat="0.23436 0 0 -0.97215">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.891 0.537 0.123 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
