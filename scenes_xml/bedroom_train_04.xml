<mujoco model="bedroom_train_04">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.275 0.05" material="floor" pos="2 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.275 0.05" material="wall" pos="2 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.225 0.05 1.25" material="wall" pos="4.05 2.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.81 0.05 1.25" material="wall" pos="3.29 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.03 4.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.03 4.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.7 4.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.84 0.05 1.25" material="wall" pos="0.74 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.2138 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.808 0.65 0.467 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.939 0.908 0.927 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.332 0.31 0.381 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.808 0.65 0.467 1"/>
    </body>
    <body name="SideTable_0" pos="2.2018 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.272 0.225 0.025" pos="0 0 0.565" rgba="0.425 0.262 0.209 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.27" pos="-0.242 0 0.27" rgba="0.425 0.262 0.209 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.27" pos="0.242 0 0.27" rgba="0.425 0.262 0.209 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.222 0.01 0.06" pos="0 0.195 0.48" rgba="0.757 0.624 0.526 1"/>
    </body>
    <body name="Desk_0" pos="0.8549 3.94 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.571 0.3 0.025" pos="0 0 0.725" rgba="0.458 0.244 0.142 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.541 0 0.35" rgba="0.458 0.244 0.142 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.541 0 0.35" rgba="0.458 0.244 0.142 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.521 0.01 0.06" pos="0 0.27 0.64" rgba="0.396 0.251 0.134 1"/>
    </body>
    <body name="Chair_0" pos="0.8549 3.52 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.643 0.519 0.337 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.643 0.519 0.337 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.643 0.519 0.337 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.643 0.519 0.337 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.643 0.519 0.337 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.643 0.519 0.337 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 1.4047 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.62297 0.25 0.40887" pos="0 0 0.40887" rgba="0.777 0.639 0.479 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.59297 0.006 0.11629" pos="0 0.253 0.13629" rgba="0.41 0.284 0.137 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.59297 0.006 0.11629" pos="0 0.253 0.40887" rgba="0.41 0.284 0.137 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.59297 0.006 0.11629" pos="0 0.253 0.68145" rgba="0.41 0.284 0.137 1"/>
    </body>
    <body name="LaundryHamper_0" pos="3.76 2.3539 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.49 0.586 0.587 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.4654 4.08 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.922 0.917 0.895 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="1.3293 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.889 0.875 0.834 1"/>
    </body>
    <body name="Shelf_0" pos="3.462 4.25 1.3449" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.635 0.528 0.351 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="4 1.9391 1.3873" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.39898 0.015 0.26791" pos="0 0.015 0.26791" rgba="0.094 0.063 0.066 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.34898 0.003 0.21791" pos="0 0.032 0.26791" rgba="0.481 0.417 0.679 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15704 0.003 0.08717" pos="-0.10469 0.036 0.3215" rgba="0.182 0.585 0.823 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10469 0.003 0.07627" pos="0.12214 0.036 0.21433" rgba="0.918 0.506 0.113 1"/>
    </body>
    <body name="Window_0" pos="0 1.88 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.67 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.62 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.71 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.88 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.66 0.03 0.025" pos="0 0.07 0.63" rgba="0.597 0.591 0.6 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.597 0.591 0.6 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.597 0.591 0.6 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.597 0.591 0.6 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.597 0.591 0.6 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.597 0.591 0.6 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.64 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.597 0.591 0.6 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.38 4.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.3306 0.3818 0.5198" quat="0.99691 0.00043 0.00023 0.07849">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.948 0.972 0.924 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.948 0.972 0.924 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.1351 4.0441 0.7499" quat="0.63394 2e-05 2e-05 0.77338">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.767 0.662 0.334 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.767 0.662 0.334 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.305 0.417 0.415 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.3691 1.3308 0.8177" quat="0.59292 -6e-05 -9e-05 0.80526">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.203 0.148 0.218 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.3562 1.7482 0.8177" quat="0.73365 0 0 -0.67953">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.147 0.188 0.222 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Watch_0" pos="2.8037 0.2841 0.5199" quat="0.60255 0 0 0.79808">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.047 0.065 0.065 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Bowl_0" pos="0.3412 0.9716 0.8177" quat="0.91044 0.0001 -8e-05 0.41365">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.562 0.306 0.702 1"/>
    </body>
    <body name="Candle_0" pos="3.2177 4.22 1.3749" quat="0.99997 0.00011 -4e-05 0.00798">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.903 0.832 0.471 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="TissueBox_0" pos="0.8561 3.9969 0.7499" quat="0.52638 0 0 -0.85025">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.059" pos="0 0 0.059" rgba="0.872 0.798 0.85 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.118" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pen_0" pos="0.3835 3.7618 0.7499" quat="0.36486 0 0 -0.93106">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.057 0.031 0.109 1"/>
    </body>
    <body name="BasketBall_0" pos="2.1124 0.2106 0.5898" quat="0.15948 0 0 -0.9872">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
  </worldbody>
</mujoco>
