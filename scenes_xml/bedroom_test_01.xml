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
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.4 0.05" material="floor" pos="2 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.4 0.05" material="wall" pos="2 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="4.05 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.355 0.05 1.25" material="wall" pos="-0.05 3.245 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.44 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.44 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.11 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.545 0.05 1.25" material="wall" pos="-0.05 0.445 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.96 2.8432 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.385 0.311 0.2 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.855 0.888 0.972 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.593 0.287 0.247 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.385 0.311 0.2 1"/>
    </body>
    <body name="SideTable_0" pos="3.765 1.8502 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.253 0.225 0.025" pos="0 0 0.617" rgba="0.392 0.287 0.206 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.296" pos="-0.223 0 0.296" rgba="0.392 0.287 0.206 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.296" pos="0.223 0 0.296" rgba="0.392 0.287 0.206 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.203 0.01 0.06" pos="0 0.195 0.532" rgba="0.668 0.495 0.302 1"/>
    </body>
    <body name="SideTable_1" pos="3.765 3.8492 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.266 0.225 0.025" pos="0 0 0.56" rgba="0.667 0.482 0.337 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2675" pos="-0.236 0 0.2675" rgba="0.667 0.482 0.337 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2675" pos="0.236 0 0.2675" rgba="0.667 0.482 0.337 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.216 0.01 0.06" pos="0 0.195 0.475" rgba="0.398 0.285 0.2 1"/>
    </body>
    <body name="Desk_0" pos="2.032 4.19 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.623 0.3 0.025" pos="0 0 0.725" rgba="0.764 0.665 0.478 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.593 0 0.35" rgba="0.764 0.665 0.478 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.593 0 0.35" rgba="0.764 0.665 0.478 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.573 0.01 0.06" pos="0 0.27 0.64" rgba="0.741 0.669 0.485 1"/>
    </body>
    <body name="Chair_0" pos="2.032 3.77 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.558 0.419 0.206 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.558 0.419 0.206 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.558 0.419 0.206 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.558 0.419 0.206 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.558 0.419 0.206 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.558 0.419 0.206 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 3.3732 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.6295 0.25 0.40553" pos="0 0 0.40553" rgba="0.628 0.483 0.36 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.5995 0.006 0.11518" pos="0 0.253 0.13518" rgba="0.575 0.36 0.234 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.5995 0.006 0.11518" pos="0 0.253 0.40553" rgba="0.575 0.36 0.234 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.5995 0.006 0.11518" pos="0 0.253 0.67588" rgba="0.575 0.36 0.234 1"/>
    </body>
    <body name="GarbageCan_0" pos="2.8266 4.33 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.209 0.161 0.165 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="4 1.8718 1.1092" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.64 0.489 0.354 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="0 2.7366 1.2454" quat="0.70711 0 0 -0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.33027" pos="0 0.012 0.33027" rgba="0.511 0.35 0.193 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.30027" pos="0 0.026 0.33027" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="0.4147 0 1.3752" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.33107 0.015 0.3362" pos="0 0.015 0.3362" rgba="0.67 0.486 0.364 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.28107 0.003 0.2862" pos="0 0.032 0.3362" rgba="0.817 0.6 0.573 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12648 0.003 0.11448" pos="-0.08432 0.036 0.40344" rgba="0.17 0.554 0.851 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08432 0.003 0.10017" pos="0.09837 0.036 0.26896" rgba="0.268 0.735 0.313 1"/>
    </body>
    <body name="Window_0" pos="2 4.5 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.53 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.48 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.57 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="2 4.5 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.52 0.03 0.025" pos="0 0.07 0.63" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.5 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.602 0.594 0.611 1"/>
    </body>
    <body name="Window_1" pos="2.455 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.555 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.505 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.595 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.455 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.545 0.03 0.025" pos="0 0.07 0.63" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.928 0.943 0.921 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.79 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.6173 2.8358 0.5198" quat="0.65831 9e-05 -1e-05 0.75275">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.927 0.949 0.955 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.927 0.949 0.955 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.862 4.2246 0.75" quat="0.9996 0 0 0.02825">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.793 0.687 0.357 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.793 0.687 0.357 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.277 0.482 0.43 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.3494 3.7669 0.811" quat="0.13738 -2e-05 -0.00011 0.99052">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.99 0.714 0.167 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.2294 3.4584 0.811" quat="0.59796 0 0 0.80153">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.264 0.682 0.312 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Vase_0" pos="0.1537 2.938 0.811" quat="0.80633 2e-05 2e-05 -0.59146">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.204 0.522 0.848 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.219 0.582 0.88 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.26 0.673 0.337 1"/>
    </body>
    <body name="Candle_0" pos="0.1229 3.1036 0.811" quat="0.88504 0 0 -0.46552">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.791 0.23 0.174 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Watch_0" pos="3.7006 1.8247 0.642" quat="0.84189 0 0 -0.53965">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.713 0.662 0.705 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="3.796 3.2308 0.52" quat="0.76601 0 0 -0.64283">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.059 0.056 0.064 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Dumbbell_0" pos="2.4285 4.09 0.75" quat="0.50402 0 0 -0.86369">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="BasketBall_0" pos="3.7936 3.8773 0.5848" quat="0.84838 0 0 -0.52938">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="DeskLamp_1" pos="1.6552 4.1607 0.75" quat="0.07497 0 0 -0.99719">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.172 0.219 0.189 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.172 0.219 0.189 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.898 0.956 0.904 1"/>
    </body>
  </worldbody>
</mujoco>
