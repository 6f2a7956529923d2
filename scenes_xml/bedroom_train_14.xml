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
    <material name="floor" rgba="0.8 0.8 0.78 1"/>
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 0.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 1.775 0.05" material="floor" pos="2.25 1.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 1.775 0.05" material="wall" pos="2.25 1.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.725 0.05 1.25" material="wall" pos="4.55 1.625 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.205 0.05 1.25" material="wall" pos="3.395 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.74 3.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.74 3.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.41 3.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.695 0.05 1.25" material="wall" pos="0.595 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.725 0.05 1.25" material="wall" pos="-0.05 1.625 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.46 1.115 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.579 0.407 0.254 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.834 0.874 0.978 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.479 0.539 0.392 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.579 0.407 0.254 1"/>
    </body>
    <body name="SideTable_0" pos="4.265 2.287 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.578" rgba="0.684 0.485 0.345 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2765" pos="-0.202 0 0.2765" rgba="0.684 0.485 0.345 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2765" pos="0.202 0 0.2765" rgba="0.684 0.485 0.345 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.493" rgba="0.448 0.301 0.139 1"/>
    </body>
    <body name="Desk_0" pos="3.3433 2.94 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.542 0.3 0.025" pos="0 0 0.725" rgba="0.812 0.694 0.529 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.512 0 0.35" rgba="0.812 0.694 0.529 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.512 0 0.35" rgba="0.812 0.694 0.529 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.492 0.01 0.06" pos="0 0.27 0.64" rgba="0.741 0.667 0.521 1"/>
    </body>
    <body name="Chair_0" pos="3.3433 2.52 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.621 0.472 0.309 1"/>
    </body>
    <body name="GarbageCan_0" pos="2.1455 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.331 0.48 0.624 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.32 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.935 0.848 0.814 1"/>
    </body>
    <body name="Shelf_0" pos="4.5 1.5323 1.2869" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.416 0.272 0.187 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="0 1.275 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.355 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.305 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.395 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.275 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.345 0.03 0.025" pos="0 0.07 0.63" rgba="0.584 0.587 0.619 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.584 0.587 0.619 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.584 0.587 0.619 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.584 0.587 0.619 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.584 0.587 0.619 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.584 0.587 0.619 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.584 0.587 0.619 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.09 3.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="4.1626 1.5452 0.5198" quat="0.72122 -0.00134 0.00064 0.69271">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.281 0.355 0.546 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.281 0.355 0.546 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.6997 2.8668 0.75" quat="0.89565 1e-05 -4e-05 -0.44476">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.704 0.681 0.748 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.704 0.681 0.748 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.976 0.862 0.771 1"/>
    </body>
    <body name="AlarmClock_0" pos="4.181 2.3816 0.603" quat="0.83967 -9e-05 6e-05 -0.5431">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.151 0.144 0.207 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="4.124 0.7209 0.52" quat="0.32286 0 0 -0.94645">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.287 0.734 0.331 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Candle_0" pos="3.6237 3.1499 0.75" quat="0.64351 7e-05 4e-05 0.76544">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.904 0.77 0.508 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Pen_0" pos="4.0552 0.4846 0.52" quat="0.95561 0 0 0.29463">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.117 0.226 0.739 1"/>
    </body>
    <body name="TeddyBear_0" pos="3.2631 2.9842 0.8297" quat="0.33315 -0.08948 -0.73259 0.58679">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.83 0.74 0.6 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.83 0.74 0.6 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.83 0.74 0.6 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.83 0.74 0.6 1"/>
    </body>
    <body name="TissueBox_0" pos="4.0145 1.0425 0.52" quat="0.95232 0 0 0.30509">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0586" pos="0 0 0.0586" rgba="0.923 0.805 0.86 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1172" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="BasketBall_0" pos="3.0416 2.9755 0.8016" quat="0.30797 0.38583 0.25897 -0.83019">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="CellPhone_0" pos="4.276 1.0051 0.52" quat="0.09829 0 0 -0.99516">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.045 0.082 0.059 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Dumbbell_0" pos="4.2328 2.2049 0.603" quat="0.34711 0 0 0.93782">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
  </worldbody>
</mujoco>
