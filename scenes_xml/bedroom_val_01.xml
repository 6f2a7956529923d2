<mujoco model="bedroom_val_01">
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
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.4 0.05" material="floor" pos="2.125 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.4 0.05" material="wall" pos="2.125 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="4.3 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.23 0.05 1.25" material="wall" pos="-0.05 3.37 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.69 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.69 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 1.36 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.67 0.05 1.25" material="wall" pos="-0.05 0.57 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.5004 3.46 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.438 0.312 0.207 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.933 0.923 0.904 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.744 0.65 0.53 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.438 0.312 0.207 1"/>
    </body>
    <body name="SideTable_0" pos="1.5284 4.265 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.54" rgba="0.572 0.371 0.202 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2575" pos="-0.202 0 0.2575" rgba="0.572 0.371 0.202 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2575" pos="0.202 0 0.2575" rgba="0.572 0.371 0.202 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.455" rgba="0.76 0.685 0.497 1"/>
    </body>
    <body name="SideTable_1" pos="3.4684 4.265 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.228 0.225 0.025" pos="0 0 0.584" rgba="0.632 0.483 0.33 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2795" pos="-0.198 0 0.2795" rgba="0.632 0.483 0.33 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2795" pos="0.198 0 0.2795" rgba="0.632 0.483 0.33 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.178 0.01 0.06" pos="0 0.195 0.499" rgba="0.626 0.526 0.332 1"/>
    </body>
    <body name="Desk_0" pos="3.94 2.8673 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.576 0.3 0.025" pos="0 0 0.725" rgba="0.406 0.276 0.178 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.546 0 0.35" rgba="0.406 0.276 0.178 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.546 0 0.35" rgba="0.406 0.276 0.178 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.526 0.01 0.06" pos="0 0.27 0.64" rgba="0.395 0.253 0.173 1"/>
    </body>
    <body name="Chair_0" pos="3.52 2.8673 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.53 0.367 0.183 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.53 0.367 0.183 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 3.5073 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.55739 0.25 0.47489" pos="0 0 0.47489" rgba="0.557 0.411 0.213 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.52739 0.006 0.1383" pos="0 0.253 0.1583" rgba="0.792 0.638 0.532 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.52739 0.006 0.1383" pos="0 0.253 0.47489" rgba="0.792 0.638 0.532 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.52739 0.006 0.1383" pos="0 0.253 0.79149" rgba="0.792 0.638 0.532 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.1 3.8215 0" quat="0.70711 0 0 0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.88 0.846 0.835 1"/>
    </body>
    <body name="Painting_0" pos="0 0.7151 1.2382" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.41702 0.015 0.22516" pos="0 0.015 0.22516" rgba="0.52 0.373 0.25 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.36702 0.003 0.17516" pos="0 0.032 0.22516" rgba="0.545 0.317 0.179 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16516 0.003 0.07006" pos="-0.11011 0.036 0.27019" rgba="0.884 0.53 0.112 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11011 0.003 0.06131" pos="0.12846 0.036 0.18013" rgba="0.323 0.672 0.385 1"/>
    </body>
    <body name="Window_0" pos="4.25 1.77 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.65 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.6 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.69 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4.25 1.77 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.64 0.03 0.025" pos="0 0.07 0.63" rgba="0.923 0.939 0.892 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.923 0.939 0.892 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.923 0.939 0.892 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.923 0.939 0.892 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.923 0.939 0.892 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.923 0.939 0.892 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.62 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.923 0.939 0.892 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 1.04 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="2.7268 4.1485 0.5198" quat="0.05835 1e-05 -6e-05 -0.9983">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.544 0.441 0.616 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.544 0.441 0.616 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.5846 4.1609 0.565" quat="0.0376 2e-05 3e-05 0.99929">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.696 0.716 0.708 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.696 0.716 0.708 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.294 0.43 0.36 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.3054 3.0635 0.9497" quat="0.67817 -8e-05 8e-05 -0.73491">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.237 0.565 0.886 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="4.0311 2.4123 0.75" quat="0.58302 0 0 -0.81246">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.887 0.508 0.111 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="CellPhone_0" pos="0.3549 3.5373 0.9497" quat="0.87632 0 0 -0.48172">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.918 0.956 0.875 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="TeddyBear_0" pos="2.259 3.9584 0.5198" quat="0.12353 0 0 -0.99234">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.835 0.722 0.562 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.835 0.722 0.562 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.835 0.722 0.562 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.835 0.722 0.562 1"/>
    </body>
    <body name="CreditCard_0" pos="3.9771 3.2587 0.75" quat="0.74516 0 0 0.66688">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.914 0.483 0.156 1"/>
    </body>
    <body name="Mug_0" pos="3.8673 2.9957 0.75" quat="0.89617 0 0.00011 0.44372">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.283 0.664 0.356 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.283 0.664 0.356 1"/>
    </body>
    <body name="Watch_0" pos="3.5804 4.2924 0.609" quat="0.95772 0 0 0.28771">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.707 0.701 0.756 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="TissueBox_0" pos="0.1311 3.4263 0.9497" quat="0.63146 0 0 -0.77541">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0521" pos="0 0 0.0521" rgba="0.945 0.897 0.894 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1042" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Candle_0" pos="3.8142 2.5827 0.75" quat="0.64242 8e-05 2e-05 0.76636">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.909 0.818 0.506 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="BasketBall_0" pos="0.2671 3.8779 0.9496" quat="0.99845 0 0 -0.05565">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Pencil_0" pos="1.3815 4.2736 0.565" quat="0.66906 0 0 -0.74321">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.979 0.81 0.211 1"/>
    </body>
  </worldbody>
</mujoco>
