<mujoco model="bedroom_test_05">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 0.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 1.775 0.05" material="floor" pos="2 1.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 1.775 0.05" material="wall" pos="2 1.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.44 0.05 1.25" material="wall" pos="4.05 0.34 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.05 1.23 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.03 1.23 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.985 1.56 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.835 0.05 1.25" material="wall" pos="4.05 2.515 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.725 0.05 1.25" material="wall" pos="-0.05 1.625 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 2.4027 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.56 0.369 0.25 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.842 0.871 0.945 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.593 0.282 0.224 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.56 0.369 0.25 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 1.4227 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.24 0.225 0.025" pos="0 0 0.527" rgba="0.763 0.636 0.48 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.251" pos="-0.21 0 0.251" rgba="0.763 0.636 0.48 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.251" pos="0.21 0 0.251" rgba="0.763 0.636 0.48 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.19 0.01 0.06" pos="0 0.195 0.442" rgba="0.681 0.513 0.341 1"/>
    </body>
    <body name="Desk_0" pos="3.2072 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.593 0.3 0.025" pos="0 0 0.725" rgba="0.767 0.653 0.502 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.563 0 0.35" rgba="0.767 0.653 0.502 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.563 0 0.35" rgba="0.767 0.653 0.502 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.543 0.01 0.06" pos="0 0.27 0.64" rgba="0.789 0.666 0.477 1"/>
    </body>
    <body name="LaundryHamper_0" pos="3.3063 3.01 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.868 0.922 0.876 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 0.605 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.266 0.464 0.574 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="0 1.31 1.4524" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.637 0.46 0.336 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3.1908 3.25 1.4545" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.304 0.015 0.22319" pos="0 0.015 0.22319" rgba="0.766 0.711 0.391 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.254 0.003 0.17319" pos="0 0.032 0.22319" rgba="0.389 0.337 0.3 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.1143 0.003 0.06928" pos="-0.0762 0.036 0.26783" rgba="0.895 0.507 0.11 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.0762 0.003 0.06062" pos="0.0889 0.036 0.17855" rgba="0.815 0.212 0.179 1"/>
    </body>
    <body name="Window_0" pos="1 3.25 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.38 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.33 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.42 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1 3.25 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.37 0.03 0.025" pos="0 0.07 0.63" rgba="0.855 0.809 0.72 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.35 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.855 0.809 0.72 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.35 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.855 0.809 0.72 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.35 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.855 0.809 0.72 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.35 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.855 0.809 0.72 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.35 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.855 0.809 0.72 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.35 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.855 0.809 0.72 1"/>
    </body>
    <body name="Window_1" pos="2.025 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.565 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.515 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.605 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.025 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.555 0.03 0.025" pos="0 0.07 0.63" rgba="0.841 0.807 0.692 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.535 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.841 0.807 0.692 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.535 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.841 0.807 0.692 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.535 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.841 0.807 0.692 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.535 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.841 0.807 0.692 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.535 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.841 0.807 0.692 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.535 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.841 0.807 0.692 1"/>
    </body>
    <body name="LightSwitch_0" pos="4 1.88 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3527 2.3256 0.5198" quat="0.75585 0.00012 -3e-05 -0.65475">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.896 0.963 0.934 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.896 0.963 0.934 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.4306 0.3824 0.75" quat="0.79769 0 0 0.60306">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.215 0.182 0.22 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.215 0.182 0.22 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.277 0.428 0.414 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.1846 1.5683 0.552" quat="0.07246 -1e-05 -0.00011 0.99737">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.87 0.485 0.134 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.0709 0.1563 0.75" quat="0.83859 0 0 0.54477">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.187 0.586 0.854 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Cloth_0" pos="3.0139 0.416 0.75" quat="0.69075 0 0 0.7231">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1462 0.1157 0.0065" pos="0 0 0.0065" rgba="0.31 0.334 0.313 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.3259 2.8941 0.52" quat="0.99645 0 0 0.0842">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mug_0" pos="3.3647 0.2083 0.75" quat="0.73768 7e-05 0.00015 -0.67515">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.928 0.722 0.237 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.928 0.722 0.237 1"/>
    </body>
    <body name="CellPhone_0" pos="0.2509 1.9098 0.52" quat="0.48324 0 0 -0.87549">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.948 0.901 0.878 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Watch_0" pos="3.7064 0.1923 0.75" quat="0.20179 0 0 0.97943">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.703 0.716 0.714 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Candle_0" pos="0.5564 2.8723 0.52" quat="0.94591 0 0 -0.32443">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.804 0.23 0.205 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="AlarmClock_1" pos="0.3196 1.3227 0.552" quat="0.75708 -8e-05 7e-05 -0.65332">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.333 0.664 0.358 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
