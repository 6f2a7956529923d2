<mujoco model="bedroom_test_08">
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
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.15 0.05" material="floor" pos="2.125 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.15 0.05" material="wall" pos="2.125 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="4.3 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.05 0.05 1.25" material="wall" pos="3.3 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.8 4.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.8 4.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.47 3.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.725 0.05 1.25" material="wall" pos="0.625 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.404 2.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.385 0.278 0.187 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.853 0.889 0.924 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.516 0.443 0.566 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.385 0.278 0.187 1"/>
    </body>
    <body name="Desk_0" pos="0.31 3.3487 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.609 0.3 0.025" pos="0 0 0.725" rgba="0.54 0.409 0.206 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.579 0 0.35" rgba="0.54 0.409 0.206 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.579 0 0.35" rgba="0.54 0.409 0.206 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.559 0.01 0.06" pos="0 0.27 0.64" rgba="0.811 0.662 0.496 1"/>
    </body>
    <body name="Chair_0" pos="0.73 3.3487 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.4 0.308 0.207 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.4 0.308 0.207 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.4 0.308 0.207 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.4 0.308 0.207 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.4 0.308 0.207 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.4 0.308 0.207 1"/>
    </body>
    <body name="Dresser_0" pos="2.1777 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.58851 0.25 0.44722" pos="0 0 0.44722" rgba="0.766 0.646 0.498 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.55851 0.006 0.12907" pos="0 0.253 0.14907" rgba="0.642 0.468 0.295 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.55851 0.006 0.12907" pos="0 0.253 0.44722" rgba="0.642 0.468 0.295 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.55851 0.006 0.12907" pos="0 0.253 0.74537" rgba="0.642 0.468 0.295 1"/>
    </body>
    <body name="LaundryHamper_0" pos="0.24 1.3809 0" quat="0.70711 0 0 -0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.505 0.569 0.568 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 0.5045 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.934 0.897 0.882 1"/>
    </body>
    <body name="Painting_0" pos="0.6241 4 1.4909" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.32843 0.015 0.28987" pos="0 0.015 0.28987" rgba="0.674 0.466 0.3 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.27843 0.003 0.23987" pos="0 0.032 0.28987" rgba="0.252 0.286 0.275 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.1253 0.003 0.09595" pos="-0.08353 0.036 0.34785" rgba="0.909 0.513 0.156 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08353 0.003 0.08396" pos="0.09745 0.036 0.2319" rgba="0.864 0.466 0.112 1"/>
    </body>
    <body name="Window_0" pos="1.195 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.515 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.465 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.555 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.195 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.505 0.03 0.025" pos="0 0.07 0.63" rgba="0.923 0.94 0.896 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.923 0.94 0.896 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.923 0.94 0.896 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.923 0.94 0.896 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.923 0.94 0.896 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.923 0.94 0.896 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.485 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.923 0.94 0.896 1"/>
    </body>
    <body name="Window_1" pos="0 2.235 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.535 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.485 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.575 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="0 2.235 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.525 0.03 0.025" pos="0 0.07 0.63" rgba="0.948 0.947 0.9 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.948 0.947 0.9 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.948 0.947 0.9 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.948 0.947 0.9 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.948 0.947 0.9 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.948 0.947 0.9 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.948 0.947 0.9 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.15 4 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.3938 3.6771 0.5197" quat="0.0133 0.00017 -9e-05 -0.99991">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.883 0.969 0.923 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.883 0.969 0.923 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.3626 3.3145 0.7497" quat="0.68664 1e-05 -2e-05 -0.727">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.677 0.692 0.724 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.677 0.692 0.724 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.268 0.427 0.428 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.6207 0.273 0.8942" quat="0.36865 -2e-05 6e-05 -0.92957">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.886 0.503 0.181 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.1449 3.5924 0.7497" quat="0.8783 0 0 -0.4781">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.586 0.31 0.71 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Pencil_0" pos="1.8172 0.4009 0.8942" quat="0.99937 0 0 -0.03535">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.964 0.82 0.174 1"/>
    </body>
    <body name="Vase_0" pos="2.4051 0.2236 0.8942" quat="0.26626 -1e-05 1e-05 0.9639">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.285 0.67 0.384 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.626 0.294 0.734 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.921 0.788 0.228 1"/>
    </body>
    <body name="BasketBall_0" pos="0.3346 2.9812 0.7497" quat="0.87095 0 0 -0.49136">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="CellPhone_0" pos="0.2816 3.8255 0.7497" quat="0.39062 0 0 0.92055">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.095 0.083 0.061 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="TeddyBear_0" pos="3.8877 3.7576 0.5197" quat="0.66706 0 0 -0.745">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.893 0.881 0.844 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.893 0.881 0.844 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.893 0.881 0.844 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.893 0.881 0.844 1"/>
    </body>
    <body name="Pen_0" pos="0.405 3.5854 0.7497" quat="0.94637 0 0 -0.3231">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.832 0.133 0.068 1"/>
    </body>
    <body name="Watch_0" pos="2.1883 0.1398 0.8942" quat="0.69986 0 0 -0.71428">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.49 0.285 0.193 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CD_1" pos="1.8663 0.1449 0.8942" quat="0.03232 0 0 -0.99948">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.972 0.718 0.211 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
