<mujoco model="bedroom_train_18">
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
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.025 0.05" material="floor" pos="2 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.025 0.05" material="wall" pos="2 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.135 0.05 1.25" material="wall" pos="1.035 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.62 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.62 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.95 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.515 0.05 1.25" material="wall" pos="3.585 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.05 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.0602 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.629 0.484 0.3 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.852 0.888 0.958 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.604 0.318 0.257 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.629 0.484 0.3 1"/>
    </body>
    <body name="Desk_0" pos="2.3999 3.44 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.532 0.3 0.025" pos="0 0 0.725" rgba="0.564 0.419 0.25 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.502 0 0.35" rgba="0.564 0.419 0.25 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.502 0 0.35" rgba="0.564 0.419 0.25 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.482 0.01 0.06" pos="0 0.27 0.64" rgba="0.792 0.648 0.488 1"/>
    </body>
    <body name="Chair_0" pos="2.3999 3.02 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.669 0.529 0.336 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.669 0.529 0.336 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.669 0.529 0.336 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.669 0.529 0.336 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.669 0.529 0.336 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.669 0.529 0.336 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 2.711 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.51319 0.25 0.47481" pos="0 0 0.47481" rgba="0.405 0.296 0.178 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.48319 0.006 0.13827" pos="0 0.253 0.15827" rgba="0.546 0.415 0.212 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.48319 0.006 0.13827" pos="0 0.253 0.47481" rgba="0.546 0.415 0.212 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.48319 0.006 0.13827" pos="0 0.253 0.79135" rgba="0.546 0.415 0.212 1"/>
    </body>
    <body name="Shelf_0" pos="4 0.4899 1.3387" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.785 0.668 0.476 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="1.8983 3.75 1.256" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.34977" pos="0 0.012 0.34977" rgba="0.719 0.729 0.764 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.31977" pos="0 0.026 0.34977" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="0 1.24 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.63 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.58 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.67 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.24 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.62 0.03 0.025" pos="0 0.07 0.63" rgba="0.83 0.807 0.703 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.6 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.83 0.807 0.703 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.6 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.83 0.807 0.703 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.6 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.83 0.807 0.703 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.6 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.83 0.807 0.703 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.6 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.83 0.807 0.703 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.6 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.83 0.807 0.703 1"/>
    </body>
    <body name="Window_1" pos="4 2.335 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.595 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.545 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.635 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="4 2.335 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.585 0.03 0.025" pos="0 0.07 0.63" rgba="0.602 0.601 0.622 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.602 0.601 0.622 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.602 0.601 0.622 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.602 0.601 0.622 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.602 0.601 0.622 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.602 0.601 0.622 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.602 0.601 0.622 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.27 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.7887 0.3754 0.5198" quat="0.99961 8e-05 -3e-05 -0.02793">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.394 0.487 0.366 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.394 0.487 0.366 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.7201 3.5858 0.75" quat="0.87238 -3e-05 -3e-05 -0.48883">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.666 0.669 0.757 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.666 0.669 0.757 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.949 0.936 0.913 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.234 3.6339 0.75" quat="0.72449 -8e-05 8e-05 -0.68929">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.946 0.744 0.192 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.2869 3.0887 0.9496" quat="0.45278 0 0 0.89162">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.944 0.727 0.209 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="BasketBall_0" pos="0.2624 2.7259 0.9495" quat="0.41852 0 0 -0.90821">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Pencil_0" pos="1.2834 0.3816 0.52" quat="0.94399 0 0 -0.32997">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.955 0.764 0.226 1"/>
    </body>
    <body name="CreditCard_0" pos="2.8513 3.2241 0.75" quat="0.99429 0 0 -0.10667">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.307 0.68 0.35 1"/>
    </body>
    <body name="Dumbbell_0" pos="1.5046 0.4023 0.52" quat="0.44517 0 0 -0.89545">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mug_0" pos="2.5264 3.6231 0.75" quat="0.28221 -9e-05 8e-05 0.95935">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.913 0.522 0.146 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.913 0.522 0.146 1"/>
    </body>
    <body name="CellPhone_0" pos="2.103 3.3064 0.75" quat="1 0 0 0.00126">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.927 0.9 0.914 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="DeskLamp_1" pos="2.2888 3.3528 0.75" quat="0.01733 1e-05 3e-05 0.99985">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.206 0.165 0.182 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.206 0.165 0.182 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.962 0.919 0.816 1"/>
    </body>
    <body name="AlarmClock_1" pos="2.4493 3.4478 0.75" quat="0.86834 -0.0001 -6e-05 0.49596">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.853 0.204 0.188 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="0.3925 2.3669 0.9496" quat="0.99666 0 0 -0.08169">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.987 0.784 0.184 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
