<mujoco model="bedroom_val_02">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 1.9 0.05" material="floor" pos="2 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 1.9 0.05" material="wall" pos="2 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.85 0.05 1.25" material="wall" pos="4.05 1.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.88 0.05 1.25" material="wall" pos="3.22 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.89 3.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.89 3.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.56 3.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.77 0.05 1.25" material="wall" pos="0.67 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 1.0684 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.765 0.651 0.53 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.868 0.864 0.961 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.74 0.641 0.554 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.765 0.651 0.53 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 2.0644 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.256 0.225 0.025" pos="0 0 0.6" rgba="0.637 0.482 0.294 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2875" pos="-0.226 0 0.2875" rgba="0.637 0.482 0.294 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2875" pos="0.226 0 0.2875" rgba="0.637 0.482 0.294 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.206 0.01 0.06" pos="0 0.195 0.515" rgba="0.663 0.522 0.293 1"/>
    </body>
    <body name="Desk_0" pos="3.69 2.595 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.515 0.3 0.025" pos="0 0 0.725" rgba="0.402 0.267 0.206 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.485 0 0.35" rgba="0.402 0.267 0.206 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.485 0 0.35" rgba="0.402 0.267 0.206 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.465 0.01 0.06" pos="0 0.27 0.64" rgba="0.79 0.667 0.539 1"/>
    </body>
    <body name="Chair_0" pos="3.27 2.595 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.451 0.294 0.134 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.451 0.294 0.134 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.451 0.294 0.134 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.451 0.294 0.134 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.451 0.294 0.134 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.451 0.294 0.134 1"/>
    </body>
    <body name="Dresser_0" pos="3.74 0.7162 0" quat="0.70711 0 0 0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.62075 0.25 0.4122" pos="0 0 0.4122" rgba="0.527 0.393 0.2 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.59075 0.006 0.1174" pos="0 0.253 0.1374" rgba="0.756 0.674 0.509 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.59075 0.006 0.1174" pos="0 0.253 0.4122" rgba="0.756 0.674 0.509 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.59075 0.006 0.1174" pos="0 0.253 0.687" rgba="0.756 0.674 0.509 1"/>
    </body>
    <body name="LaundryHamper_0" pos="0.24 2.9193 0" quat="0.70711 0 0 -0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.711 0.635 0.445 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="1.7225 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.148 0.155 0.18 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.6021 3.35 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.903 0.926 0.933 1"/>
    </body>
    <body name="Painting_0" pos="4 1.7928 1.4245" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.31729 0.015 0.28716" pos="0 0.015 0.28716" rgba="0.452 0.3 0.202 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.26729 0.003 0.23716" pos="0 0.032 0.28716" rgba="0.629 0.366 0.58 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12028 0.003 0.09487" pos="-0.08019 0.036 0.3446" rgba="0.936 0.761 0.174 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08019 0.003 0.08301" pos="0.09355 0.036 0.22973" rgba="0.263 0.695 0.359 1"/>
    </body>
    <body name="Window_0" pos="0.965 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.405 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.355 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.445 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0.965 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.395 0.03 0.025" pos="0 0.07 0.63" rgba="0.853 0.805 0.705 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.853 0.805 0.705 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.853 0.805 0.705 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.853 0.805 0.705 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.853 0.805 0.705 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.853 0.805 0.705 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.853 0.805 0.705 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.24 3.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3579 1.022 0.5197" quat="0.68052 0.00018 6e-05 -0.73273">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.618 0.26 0.28 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.618 0.26 0.28 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.8384 2.7515 0.7497" quat="0.20687 0 0 0.97837">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.806 0.736 0.382 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.806 0.736 0.382 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.262 0.469 0.384 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.5884 1.1998 0.8241" quat="0.55486 -4e-05 5e-05 -0.83194">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.961 0.759 0.229 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.6215 2.7183 0.7497" quat="0.7962 0 0 -0.60503">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.91 0.52 0.173 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Book_0" pos="3.7837 2.2493 0.7497" quat="0.90417 0 0 0.42718">
      <geom name="Book_0_g0" type="box" group="1" size="0.0716 0.1232 0.0103" pos="0 0 0.0103" rgba="0.31 0.347 0.388 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1182 0.0073" pos="0.0721 0 0.0103" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Laptop_0" pos="3.7638 0.8575 0.8241" quat="0.38686 2e-05 -5e-05 -0.92214">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.211 0.195 0.176 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.211 0.195 0.176 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Mug_0" pos="0.2963 1.5978 0.5197" quat="0.32636 6e-05 -1e-05 -0.94525">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.949 0.764 0.209 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.949 0.764 0.209 1"/>
    </body>
    <body name="BasketBall_0" pos="0.2099 2.1228 0.6247" quat="0.53289 0 0 0.84619">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Watch_0" pos="3.7417 2.4852 0.7497" quat="0.67746 0 0 0.73556">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.688 0.721 0.756 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Cloth_0" pos="3.7 0.3008 0.8241" quat="0.74329 0 0 -0.66897">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1462 0.1385 0.0076" pos="0 0 0.0076" rgba="0.427 0.497 0.395 1"/>
    </body>
    <body name="CreditCard_0" pos="3.6204 2.9712 0.7497" quat="0.15228 0 0 0.98834">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.217 0.571 0.819 1"/>
    </body>
    <body name="AlarmClock_1" pos="3.6805 0.5989 0.8241" quat="0.18724 -1e-05 -6e-05 0.98231">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.321 0.675 0.328 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
