<mujoco model="bedroom_train_07">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.025 0.05" material="floor" pos="2 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.025 0.05" material="wall" pos="2 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.05 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.22 0.05 1.25" material="wall" pos="-0.05 2.63 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 0.96 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 0.96 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.63 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.305 0.05 1.25" material="wall" pos="-0.05 0.205 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.96 1.2443 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.524 0.387 0.229 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.892 0.935 0.93 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.368 0.374 0.55 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.524 0.387 0.229 1"/>
    </body>
    <body name="SideTable_0" pos="3.765 2.3323 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.248 0.225 0.025" pos="0 0 0.566" rgba="0.452 0.258 0.167 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2705" pos="-0.218 0 0.2705" rgba="0.452 0.258 0.167 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2705" pos="0.218 0 0.2705" rgba="0.452 0.258 0.167 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.198 0.01 0.06" pos="0 0.195 0.481" rgba="0.627 0.525 0.335 1"/>
    </body>
    <body name="Desk_0" pos="0.31 2.1246 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.571 0.3 0.025" pos="0 0 0.725" rgba="0.422 0.286 0.152 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.541 0 0.35" rgba="0.422 0.286 0.152 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.541 0 0.35" rgba="0.422 0.286 0.152 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.521 0.01 0.06" pos="0 0.27 0.64" rgba="0.423 0.263 0.186 1"/>
    </body>
    <body name="Chair_0" pos="0.73 2.1246 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.623 0.461 0.344 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.623 0.461 0.344 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.623 0.461 0.344 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.623 0.461 0.344 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.623 0.461 0.344 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.623 0.461 0.344 1"/>
    </body>
    <body name="Dresser_0" pos="1.1384 3.49 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.59975 0.25 0.46699" pos="0 0 0.46699" rgba="0.674 0.51 0.335 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.56975 0.006 0.13566" pos="0 0.253 0.15566" rgba="0.568 0.398 0.182 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.56975 0.006 0.13566" pos="0 0.253 0.46699" rgba="0.568 0.398 0.182 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.56975 0.006 0.13566" pos="0 0.253 0.77832" rgba="0.568 0.398 0.182 1"/>
    </body>
    <body name="LaundryHamper_0" pos="2.7356 3.51 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.875 0.895 0.881 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="4 2.0382 1.2402" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.44945 0.015 0.30688" pos="0 0.015 0.30688" rgba="0.771 0.655 0.509 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.39945 0.003 0.25688" pos="0 0.032 0.30688" rgba="0.633 0.733 0.572 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17975 0.003 0.10275" pos="-0.11984 0.036 0.36826" rgba="0.863 0.538 0.188 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11984 0.003 0.08991" pos="0.13981 0.036 0.24551" rgba="0.563 0.299 0.684 1"/>
    </body>
    <body name="Window_0" pos="2.02 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.66 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.61 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.7 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="2.02 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.65 0.03 0.025" pos="0 0.07 0.63" rgba="0.585 0.594 0.638 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.63 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.585 0.594 0.638 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.63 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.585 0.594 0.638 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.63 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.585 0.594 0.638 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.63 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.585 0.594 0.638 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.63 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.585 0.594 0.638 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.63 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.585 0.594 0.638 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.31 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.5885 1.0787 0.5197" quat="0.68809 0.00032 2e-05 0.72562">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.682 0.707 0.515 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.682 0.707 0.515 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.1798 2.5318 0.7497" quat="0.58978 1e-05 -1e-05 0.80757">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.216 0.144 0.226 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.216 0.144 0.226 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.924 0.924 0.889 1"/>
    </body>
    <body name="AlarmClock_0" pos="1.4316 3.4498 0.9337" quat="0.56841 -4e-05 5e-05 -0.82274">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.845 0.226 0.232 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.0166 3.4958 0.9337" quat="0.27191 0 0 -0.96232">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.613 0.284 0.708 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Pen_0" pos="0.1389 2.1376 0.7497" quat="0.39389 0 0 0.91916">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.099 0.17 0.686 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.1927 1.9543 0.7497" quat="0.21111 0 0 -0.97746">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CreditCard_0" pos="0.4574 2.2971 0.7497" quat="0.39976 0 0 0.91662">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.265 0.698 0.37 1"/>
    </body>
    <body name="TeddyBear_0" pos="3.7487 2.2997 0.5907" quat="0.98506 -1e-05 -6e-05 0.17223">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.845 0.754 0.579 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.845 0.754 0.579 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.845 0.754 0.579 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.845 0.754 0.579 1"/>
    </body>
    <body name="KeyChain_0" pos="3.4282 1.5226 0.5197" quat="0.99497 2e-05 -1e-05 0.10016">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Mug_0" pos="1.4789 3.6568 0.9337" quat="0.17293 4e-05 0 -0.98493">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.301 0.666 0.32 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.301 0.666 0.32 1"/>
    </body>
    <body name="Candle_0" pos="0.5105 1.6287 0.7497" quat="0.29199 5e-05 -1e-05 -0.95642">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.921 0.81 0.484 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Box_0" pos="3.6882 1.6983 0.5197" quat="0.99888 0 0 -0.04735">
      <geom name="Box_0_g0" type="box" group="1" size="0.1657 0.1345 0.0661" pos="0 0 0.0661" rgba="0.803 0.676 0.465 1"/>
    </body>
  </worldbody>
</mujoco>
