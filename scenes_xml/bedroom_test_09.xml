<mujoco model="bedroom_test_09">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.8 0.8 0.78 1"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.15 0.05" material="floor" pos="2.125 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.15 0.05" material="wall" pos="2.125 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.035 0.05 1.25" material="wall" pos="0.935 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.42 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.42 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.75 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.74 0.05 1.25" material="wall" pos="3.61 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="4.3 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.0553 2.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.629 0.466 0.357 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.91 0.898 0.916 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.343 0.425 0.558 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.629 0.466 0.357 1"/>
    </body>
    <body name="SideTable_0" pos="0.8573 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.258 0.225 0.025" pos="0 0 0.561" rgba="0.386 0.319 0.174 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.268" pos="-0.228 0 0.268" rgba="0.386 0.319 0.174 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.268" pos="0.228 0 0.268" rgba="0.386 0.319 0.174 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.208 0.01 0.06" pos="0 0.195 0.476" rgba="0.762 0.691 0.487 1"/>
    </body>
    <body name="SideTable_1" pos="3.2293 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.234 0.225 0.025" pos="0 0 0.576" rgba="0.677 0.536 0.303 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2755" pos="-0.204 0 0.2755" rgba="0.677 0.536 0.303 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2755" pos="0.204 0 0.2755" rgba="0.677 0.536 0.303 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.184 0.01 0.06" pos="0 0.195 0.491" rgba="0.656 0.476 0.34 1"/>
    </body>
    <body name="Desk_0" pos="3.94 1.3182 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.618 0.3 0.025" pos="0 0 0.725" rgba="0.446 0.3 0.183 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.588 0 0.35" rgba="0.446 0.3 0.183 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.588 0 0.35" rgba="0.446 0.3 0.183 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.568 0.01 0.06" pos="0 0.27 0.64" rgba="0.811 0.651 0.481 1"/>
    </body>
    <body name="Chair_0" pos="3.52 1.3182 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.56 0.381 0.219 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.56 0.381 0.219 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.56 0.381 0.219 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.56 0.381 0.219 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.56 0.381 0.219 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.56 0.381 0.219 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 3.0493 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.543 0.25 0.40852" pos="0 0 0.40852" rgba="0.698 0.497 0.309 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.513 0.006 0.11617" pos="0 0.253 0.13617" rgba="0.39 0.284 0.205 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.513 0.006 0.11617" pos="0 0.253 0.40852" rgba="0.39 0.284 0.205 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.513 0.006 0.11617" pos="0 0.253 0.68086" rgba="0.39 0.284 0.205 1"/>
    </body>
    <body name="LaundryHamper_0" pos="0.24 1.2408 0" quat="0.70711 0 0 -0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.763 0.661 0.443 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.6956 3.83 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.664 0.74 0.738 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.1 2.6409 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.93 0.939 0.914 1"/>
    </body>
    <body name="Mirror_0" pos="2.6023 4 1.2737" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.32079" pos="0 0.012 0.32079" rgba="0.913 0.943 0.928 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.29079" pos="0 0.026 0.32079" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="0 3.1354 1.3033" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.35281 0.015 0.32256" pos="0 0.015 0.32256" rgba="0.657 0.472 0.343 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.30281 0.003 0.27256" pos="0 0.032 0.32256" rgba="0.536 0.402 0.671 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.13626 0.003 0.10902" pos="-0.09084 0.036 0.38707" rgba="0.183 0.527 0.882 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.09084 0.003 0.0954" pos="0.10598 0.036 0.25805" rgba="0.311 0.714 0.36 1"/>
    </body>
    <body name="Window_0" pos="0 1.69 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.7 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.65 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.74 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.69 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.69 0.03 0.025" pos="0 0.07 0.63" rgba="0.861 0.807 0.707 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.67 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.861 0.807 0.707 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.67 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.861 0.807 0.707 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.67 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.861 0.807 0.707 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.67 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.861 0.807 0.707 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.67 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.861 0.807 0.707 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.67 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.861 0.807 0.707 1"/>
    </body>
    <body name="Window_1" pos="4.25 1.965 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.395 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.345 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.435 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="4.25 1.965 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.385 0.03 0.025" pos="0 0.07 0.63" rgba="0.61 0.615 0.623 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.61 0.615 0.623 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.61 0.615 0.623 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.61 0.615 0.623 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.61 0.615 0.623 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.61 0.615 0.623 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.61 0.615 0.623 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.07 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="2.3745 3.6372 0.5197" quat="0.08305 -0.0002 -0.00024 -0.99655">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.56 0.428 0.617 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.56 0.428 0.617 1"/>
    </body>
    <body name="Pillow_1" pos="1.5778 3.5951 0.5197" quat="0.01056 -6e-05 8e-05 0.99994">
      <geom name="Pillow_1_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.946 0.882 0.943 1"/>
      <geom name="Pillow_1_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.946 0.882 0.943 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.9555 1.3017 0.7497" quat="0.9953 -2e-05 1e-05 -0.09688">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.808 0.661 0.357 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.808 0.661 0.357 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.932 0.907 0.918 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.0791 2.6573 0.8168" quat="0.63868 -4e-05 5e-05 -0.76947">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.846 0.184 0.165 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.8763 1.8013 0.7497" quat="0.02998 0 0 -0.99955">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.863 0.473 0.179 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="CellPhone_0" pos="3.2312 3.7556 0.6007" quat="0.22211 0 0 -0.97502">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.163 0.168 0.172 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Candle_0" pos="0.3663 3.3521 0.8168" quat="0.98734 -1e-05 -5e-05 0.15865">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.862 0.837 0.512 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Box_0" pos="0.8792 3.7176 0.5857" quat="0.99936 0 0 -0.03581">
      <geom name="Box_0_g0" type="box" group="1" size="0.1448 0.1345 0.0681" pos="0 0 0.0681" rgba="0.729 0.574 0.366 1"/>
    </body>
    <body name="Vase_0" pos="0.2382 2.6425 0.8168" quat="0.9131 0 1e-05 0.40773">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.603 0.306 0.707 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.225 0.529 0.872 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.334 0.73 0.375 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.3012 3.209 0.8168" quat="0.98464 0 0 0.17459">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="TissueBox_0" pos="0.2744 2.9316 0.8168" quat="0.97825 0 0 0.20742">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.052" pos="0 0 0.052" rgba="0.948 0.967 0.886 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.104" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CreditCard_0" pos="0.111 3.4573 0.8168" quat="0.37317 0 0 0.92776">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.873 0.483 0.112 1"/>
    </body>
    <body name="Watch_0" pos="3.8794 0.8591 0.7497" quat="0.99984 0 0 -0.01774">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.47 0.328 0.23 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pen_0" pos="0.356 3.0789 0.8168" quat="0.99678 0 0 0.08015">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.061 0.061 0.078 1"/>
    </body>
    <body name="AlarmClock_1" pos="4.0098 0.8095 0.7497" quat="0.49691 -3e-05 5e-05 -0.8678">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.928 0.772 0.18 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
