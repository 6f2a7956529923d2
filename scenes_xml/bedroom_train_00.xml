<mujoco model="bedroom_train_00">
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
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 1.9 0.05" material="floor" pos="2.125 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 1.9 0.05" material="wall" pos="2.125 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.21 0.05 1.25" material="wall" pos="4.3 0.11 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.3 0.77 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.28 0.77 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.235 1.1 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="1.19 0.05 1.25" material="wall" pos="4.3 2.41 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.21 2.6417 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.776 0.677 0.537 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.863 0.873 0.972 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.656 0.293 0.259 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.776 0.677 0.537 1"/>
    </body>
    <body name="Desk_0" pos="1.0404 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.595 0.3 0.025" pos="0 0 0.725" rgba="0.522 0.341 0.238 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.565 0 0.35" rgba="0.522 0.341 0.238 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.565 0 0.35" rgba="0.522 0.341 0.238 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.545 0.01 0.06" pos="0 0.27 0.64" rgba="0.574 0.346 0.248 1"/>
    </body>
    <body name="Chair_0" pos="1.0404 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.647 0.496 0.334 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 1.6367 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.53439 0.25 0.46342" pos="0 0 0.46342" rgba="0.404 0.275 0.174 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.50439 0.006 0.13447" pos="0 0.253 0.15447" rgba="0.803 0.691 0.537 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.50439 0.006 0.13447" pos="0 0.253 0.46342" rgba="0.803 0.691 0.537 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.50439 0.006 0.13447" pos="0 0.253 0.77237" rgba="0.803 0.691 0.537 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 0.4325 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.946 0.934 0.917 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="1.3631 0 1.3531" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.563 0.373 0.18 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.2 3.5 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.46 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.41 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.5 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.2 3.5 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.45 0.03 0.025" pos="0 0.07 0.63" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
    </body>
    <body name="Window_1" pos="0 1.465 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.415 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.365 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.455 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="0 1.465 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.405 0.03 0.025" pos="0 0.07 0.63" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.25 1.42 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.8766 2.9012 0.5198" quat="0.70976 4e-05 4e-05 0.70444">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.299 0.375 0.55 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.299 0.375 0.55 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.4248 0.3247 0.75" quat="0.47289 0 0 -0.88112">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.203 0.196 0.206 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.203 0.196 0.206 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.336 0.452 0.366 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.6407 0.0973 0.75" quat="0.98541 -0.00011 2e-05 -0.1702">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.195 0.199 0.223 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.6543 0.4297 0.75" quat="0.55554 0 0 -0.83149">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.215 0.518 0.87 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Book_0" pos="3.8116 2.1996 0.52" quat="0.03074 -1e-05 0 0.99953">
      <geom name="Book_0_g0" type="box" group="1" size="0.0912 0.111 0.0228" pos="0 0 0.0228" rgba="0.532 0.421 0.577 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.106 0.0198" pos="0.0917 0 0.0228" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="BaseballBat_0" pos="1.2004 0.1255 0.7499" quat="0.9997 0 -5e-05 0.0244">
      <geom name="BaseballBat_0_g0" type="capsule" group="1" size="0.03 0.2" pos="0.1 0 0.03" euler="0 1.5708 0" rgba="0.521 0.415 0.234 1"/>
      <geom name="BaseballBat_0_g1" type="capsule" group="1" size="0.015 0.15" pos="-0.22 0 0.03" euler="0 1.5708 0" rgba="0.521 0.415 0.234 1"/>
    </body>
    <body name="CreditCard_0" pos="4.0273 2.3975 0.52" quat="0.37503 0 0 0.92701">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.954 0.783 0.166 1"/>
    </body>
    <body name="TeddyBear_0" pos="0.3422 1.577 0.9267" quat="0.99335 0.00023 0.00038 -0.11515">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.864 0.867 0.895 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.864 0.867 0.895 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.864 0.867 0.895 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.864 0.867 0.895 1"/>
    </body>
    <body name="Mug_0" pos="1.4982 0.0463 1.3831" quat="0.16547 9e-05 8e-05 -0.98621">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.637 0.327 0.676 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.637 0.327 0.676 1"/>
    </body>
    <body name="BasketBall_0" pos="0.3008 1.9696 0.9267" quat="0.99588 0 0 0.09073">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Watch_0" pos="4.0785 2.1294 0.52" quat="0.00388 0 0 0.99999">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.088 0.102 0.078 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="TissueBox_0" pos="1.1457 0.3291 0.75" quat="0.36235 0 0 0.93204">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0515" pos="0 0 0.0515" rgba="0.927 0.897 0.877 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.103" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pen_0" pos="0.1869 1.2926 0.9268" quat="0.37328 0 0 0.92772">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.776 0.095 0.069 1"/>
    </body>
  </worldbody>
</mujoco>
