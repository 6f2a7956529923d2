<mujoco model="bedroom_train_17">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 2.15 0.05" material="floor" pos="1.875 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 2.15 0.05" material="wall" pos="1.875 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="3.8 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.175 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.55 0.05 1.25" material="wall" pos="2.55 3.55 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.35 0.05 1.25" material="wall" pos="1.25 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="0.81 0.05 1.25" material="wall" pos="-0.05 3.29 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.03 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.03 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.7 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="0.84 0.05 1.25" material="wall" pos="-0.05 0.74 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.71 1.721 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.585 0.369 0.183 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.903 0.905 0.879 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.318 0.326 0.388 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.585 0.369 0.183 1"/>
    </body>
    <body name="SideTable_0" pos="3.515 0.752 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.229 0.225 0.025" pos="0 0 0.555" rgba="0.402 0.265 0.196 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.265" pos="-0.199 0 0.265" rgba="0.402 0.265 0.196 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.265" pos="0.199 0 0.265" rgba="0.402 0.265 0.196 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.179 0.01 0.06" pos="0 0.195 0.47" rgba="0.587 0.351 0.18 1"/>
    </body>
    <body name="Desk_0" pos="0.8469 3.69 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.608 0.3 0.025" pos="0 0 0.725" rgba="0.626 0.503 0.363 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.578 0 0.35" rgba="0.626 0.503 0.363 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.578 0 0.35" rgba="0.626 0.503 0.363 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.558 0.01 0.06" pos="0 0.27 0.64" rgba="0.441 0.275 0.199 1"/>
    </body>
    <body name="Chair_0" pos="0.8469 3.27 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.694 0.466 0.359 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.694 0.466 0.359 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.694 0.466 0.359 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.694 0.466 0.359 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.694 0.466 0.359 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.694 0.466 0.359 1"/>
    </body>
    <body name="Dresser_0" pos="1.0719 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.51331 0.25 0.44473" pos="0 0 0.44473" rgba="0.381 0.243 0.16 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.48331 0.006 0.12824" pos="0 0.253 0.14824" rgba="0.565 0.364 0.219 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.48331 0.006 0.12824" pos="0 0.253 0.44473" rgba="0.565 0.364 0.219 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.48331 0.006 0.12824" pos="0 0.253 0.74121" rgba="0.565 0.364 0.219 1"/>
    </body>
    <body name="Shelf_0" pos="3.1268 0 1.2501" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.567 0.374 0.229 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="3.75 2.374 1.276" quat="0.70711 0 0 0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.33559" pos="0 0.012 0.33559" rgba="0.571 0.412 0.229 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.30559" pos="0 0.026 0.33559" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="1.35 4 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.59 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.54 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.63 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.35 4 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.58 0.03 0.025" pos="0 0.07 0.63" rgba="0.864 0.809 0.703 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.864 0.809 0.703 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.864 0.809 0.703 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.864 0.809 0.703 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.864 0.809 0.703 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.864 0.809 0.703 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.56 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.864 0.809 0.703 1"/>
    </body>
    <body name="Window_1" pos="1.305 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.685 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.635 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.725 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="1.305 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.675 0.03 0.025" pos="0 0.07 0.63" rgba="0.607 0.6 0.625 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.655 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.607 0.6 0.625 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.655 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.607 0.6 0.625 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.655 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.607 0.6 0.625 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.655 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.607 0.6 0.625 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.655 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.607 0.6 0.625 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.655 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.607 0.6 0.625 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.38 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.4116 1.8953 0.5198" quat="0.68294 0.0001 0.00029 0.73048">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.941 0.903 0.957 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.941 0.903 0.957 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.4545 0.7693 0.58" quat="0.64438 -3e-05 1e-05 -0.76471">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.641 0.705 0.718 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.641 0.705 0.718 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.971 0.863 0.796 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.6237 0.6512 0.58" quat="0.67791 -8e-05 8e-05 -0.73515">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.148 0.205 0.178 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.0407 3.5813 0.75" quat="0.54117 0 0 0.84091">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.273 0.735 0.314 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="BaseballBat_0" pos="0.7939 3.8452 0.7499" quat="0.995 -1e-05 -5e-05 -0.09988">
      <geom name="BaseballBat_0_g0" type="capsule" group="1" size="0.03 0.2" pos="0.1 0 0.03" euler="0 1.5708 0" rgba="0.582 0.366 0.245 1"/>
      <geom name="BaseballBat_0_g1" type="capsule" group="1" size="0.015 0.15" pos="-0.22 0 0.03" euler="0 1.5708 0" rgba="0.582 0.366 0.245 1"/>
    </body>
    <body name="TennisRacket_0" pos="3.386 1.2584 0.52" quat="0.00925 0.00035 1e-05 -0.99996">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Pen_0" pos="3.3167 1.4983 0.52" quat="0.49226 0 0 -0.87045">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.778 0.133 0.081 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.6237 3.6457 0.75" quat="0.06949 0 0 -0.99758">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mug_0" pos="1.5086 0.2751 0.8894" quat="0.70362 -0.00012 1e-05 0.71057">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.19 0.189 0.173 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.19 0.189 0.173 1"/>
    </body>
    <body name="Pencil_0" pos="1.3072 3.6108 0.75" quat="0.93592 0 0 -0.35221">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.923 0.826 0.198 1"/>
    </body>
    <body name="Book_0" pos="0.7948 0.2277 0.8894" quat="0.7692 0 1e-05 -0.639">
      <geom name="Book_0_g0" type="box" group="1" size="0.0835 0.1284 0.0245" pos="0 0 0.0245" rgba="0.604 0.262 0.272 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1234 0.0215" pos="0.084 0 0.0245" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Cloth_0" pos="1.2573 0.274 0.8894" quat="0.82351 0 0 0.5673">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1559 0.1406 0.0054" pos="0 0 0.0054" rgba="0.685 0.631 0.552 1"/>
    </body>
    <body name="AlarmClock_1" pos="0.3464 3.5384 0.75" quat="0.39569 -4e-05 -0.0001 0.91839">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.196 0.199 0.164 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="1.2305 3.7558 0.75" quat="0.02159 0 0 -0.99977">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.171 0.58 0.828 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
