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
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.15 0.05" material="floor" pos="2.25 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.15 0.05" material="wall" pos="2.25 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.21 0.05 1.25" material="wall" pos="4.55 0.11 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.55 0.77 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.53 0.77 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.485 1.1 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="1.44 0.05 1.25" material="wall" pos="4.55 2.66 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.46 3.1264 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.776 0.677 0.537 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.863 0.873 0.972 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.656 0.293 0.259 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.776 0.677 0.537 1"/>
    </body>
    <body name="SideTable_0" pos="4.265 2.0424 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.244 0.225 0.025" pos="0 0 0.568" rgba="0.741 0.669 0.528 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2715" pos="-0.214 0 0.2715" rgba="0.741 0.669 0.528 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2715" pos="0.214 0 0.2715" rgba="0.741 0.669 0.528 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.194 0.01 0.06" pos="0 0.195 0.483" rgba="0.804 0.699 0.469 1"/>
    </body>
    <body name="Desk_0" pos="1.0768 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.595 0.3 0.025" pos="0 0 0.725" rgba="0.522 0.341 0.238 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.565 0 0.35" rgba="0.522 0.341 0.238 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.565 0 0.35" rgba="0.522 0.341 0.238 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.545 0.01 0.06" pos="0 0.27 0.64" rgba="0.574 0.346 0.248 1"/>
    </body>
    <body name="Chair_0" pos="1.0768 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.647 0.496 0.334 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.647 0.496 0.334 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 1.8634 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.53439 0.25 0.46342" pos="0 0 0.46342" rgba="0.404 0.275 0.174 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.50439 0.006 0.13447" pos="0 0.253 0.15447" rgba="0.803 0.691 0.537 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.50439 0.006 0.13447" pos="0 0.253 0.46342" rgba="0.803 0.691 0.537 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.50439 0.006 0.13447" pos="0 0.253 0.77237" rgba="0.803 0.691 0.537 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 0.4753 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.946 0.934 0.917 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="1.4277 0 1.3531" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.563 0.373 0.18 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.23 4 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.46 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.41 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.5 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.23 4 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.45 0.03 0.025" pos="0 0.07 0.63" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.43 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.933 0.935 0.921 1"/>
    </body>
    <body name="Window_1" pos="0 1.645 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.415 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.365 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.455 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="0 1.645 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.405 0.03 0.025" pos="0 0.07 0.63" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.385 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.841 0.809 0.703 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.5 1.42 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="4.1266 3.3859 0.5198" quat="0.70976 9e-05 0.00023 0.70444">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.299 0.375 0.55 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.299 0.375 0.55 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.4612 0.3247 0.75" quat="0.47289 -2e-05 2e-05 -0.88112">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.203 0.196 0.206 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.203 0.196 0.206 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.336 0.452 0.366 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.6771 0.0973 0.75" quat="0.98541 -0.00011 2e-05 -0.1702">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.195 0.199 0.223 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.6907 0.4297 0.75" quat="0.55554 0 0 -0.83149">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.215 0.518 0.87 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Book_0" pos="4.0616 2.6843 0.52" quat="0.03074 -1e-05 0 0.99953">
      <geom name="Book_0_g0" type="box" group="1" size="0.0912 0.111 0.0228" pos="0 0 0.0228" rgba="0.532 0.421 0.577 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.106 0.0198" pos="0.0917 0 0.0228" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="BaseballBat_0" pos="1.2368 0.1255 0.7499" quat="0.9997 0 -5e-05 0.0244">
      <geom name="BaseballBat_0_g0" type="capsule" group="1" size="0.03 0.2" pos="0.1 0 0.03" euler="0 1.5708 0" rgba="0.521 0.415 0.234 1"/>
      <geom name="BaseballBat_0_g1" type="capsule" group="1" size="0.015 0.15" pos="-0.22 0 0.03" euler="0 1.5708 0" rgba="0.521 0.415 0.234 1"/>
    </body>
    <body name="CreditCard_0" pos="4.2773 2.8822 0.52" quat="0.37503 0 0 0.92701">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.954 0.783 0.166 1"/>
    </body>
    <body name="TeddyBear_0" pos="0.3159 1.7468 1.004" quat="0.66362 0.69878 0.22554 0.14298">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.864 0.867 0.895 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.864 0.867 0.895 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.864 0.867 0.895 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.864 0.867 0.895 1"/>
    </body>
    <body name="BasketBall_0" pos="4.2798 2.0213 0.5928" quat="0.95373 0 0 0.30067">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Watch_0" pos="1.5895 0.0891 1.3831" quat="0.63598 0 0 -0.77171">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.055 0.042 0.091 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="TissueBox_0" pos="0.2845 2.2147 0.9268" quat="0.34124 0 0 0.93998">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0598" pos="0 0 0.0598" rgba="0.922 0.787 0.849 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1196" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pen_0" pos="0.8699 0.3671 0.75" quat="0.13543 0 0 0.99079">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.035 0.08 0.047 1"/>
    </body>
  </worldbody>
</mujoco>
