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
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 0.9 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.1 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 1.65 0.05" material="floor" pos="2.125 1.5 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 1.65 0.05" material="wall" pos="2.125 1.5 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="4.3 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.12 0.05 1.25" material="wall" pos="3.23 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.66 3.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.66 3.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.33 2.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.655 0.05 1.25" material="wall" pos="0.555 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.6 0.05 1.25" material="wall" pos="-0.05 1.5 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="3.21 1.0779 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.579 0.407 0.254 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.834 0.874 0.978 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.479 0.539 0.392 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.579 0.407 0.254 1"/>
    </body>
    <body name="SideTable_0" pos="4.015 2.2499 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.578" rgba="0.684 0.485 0.345 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2765" pos="-0.202 0 0.2765" rgba="0.684 0.485 0.345 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2765" pos="0.202 0 0.2765" rgba="0.684 0.485 0.345 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.493" rgba="0.448 0.301 0.139 1"/>
    </body>
    <body name="Desk_0" pos="3.1383 2.69 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.542 0.3 0.025" pos="0 0 0.725" rgba="0.812 0.694 0.529 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.512 0 0.35" rgba="0.812 0.694 0.529 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.512 0 0.35" rgba="0.812 0.694 0.529 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.492 0.01 0.06" pos="0 0.27 0.64" rgba="0.741 0.667 0.521 1"/>
    </body>
    <body name="Chair_0" pos="3.1383 2.27 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.621 0.472 0.309 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.621 0.472 0.309 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.3277 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.331 0.48 0.624 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.8376 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.903 0.846 0.792 1"/>
    </body>
    <body name="Shelf_0" pos="4.25 2.5151 1.4318" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.511 0.344 0.193 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3.5069 0 1.2782" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.45985 0.015 0.25409" pos="0 0.015 0.25409" rgba="0.678 0.526 0.292 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.40985 0.003 0.20409" pos="0 0.032 0.25409" rgba="0.609 0.521 0.69 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18443 0.003 0.08164" pos="-0.12295 0.036 0.30491" rgba="0.931 0.749 0.171 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12295 0.003 0.07143" pos="0.14345 0.036 0.20328" rgba="0.307 0.661 0.375 1"/>
    </body>
    <body name="Window_0" pos="0 1.205 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.355 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.305 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.395 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.205 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.345 0.03 0.025" pos="0 0.07 0.63" rgba="0.847 0.798 0.711 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.847 0.798 0.711 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.847 0.798 0.711 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.847 0.798 0.711 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.847 0.798 0.711 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.847 0.798 0.711 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.325 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.847 0.798 0.711 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.01 3 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.8829 1.0608 0.5198" quat="0.76269 -4e-05 -2e-05 0.64676">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.29 0.28 0.355 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.29 0.28 0.355 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.1429 2.7952 0.75" quat="0.86853 -3e-05 -2e-05 -0.49563">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.143 0.155 0.163 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.143 0.155 0.163 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.3 0.428 0.396 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.9072 2.2908 0.631" quat="0.2703 -0.27024 -0.65341 0.65343">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.612 0.272 0.714 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="4.1307 2.3526 1.461" quat="0.99578 0.00033 -0.00031 -0.0918">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.612 0.337 0.705 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Book_0" pos="3.4415 2.7439 0.75" quat="0.32038 1e-05 0 -0.94729">
      <geom name="Book_0_g0" type="box" group="1" size="0.0974 0.1258 0.0214" pos="0 0 0.0214" rgba="0.479 0.528 0.408 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1208 0.0184" pos="0.0979 0 0.0214" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Pen_0" pos="2.704 2.681 0.75" quat="0.34152 0 0 0.93987">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.772 0.066 0.088 1"/>
    </body>
    <body name="CellPhone_0" pos="3.8584 1.7965 0.52" quat="0.46744 0 0 -0.88403">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.181 0.173 0.183 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Candle_0" pos="3.6874 1.7392 0.52" quat="0.99362 -7e-05 5e-05 -0.11279">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.868 0.766 0.51 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Watch_0" pos="3.7936 0.4102 0.52" quat="0.35973 0 0 -0.93306">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.095 0.106 0.106 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="TissueBox_0" pos="4.0232 1.5463 0.52" quat="0.60822 0 0 -0.79377">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0583" pos="0 0 0.0583" rgba="0.865 0.781 0.828 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1166" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Bowl_0" pos="2.8784 2.8091 0.75" quat="0.99281 7e-05 -0.00011 0.11967">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.97 0.767 0.19 1"/>
    </body>
    <body name="CD_1" pos="3.7895 1.5105 0.52" quat="0.14224 0 0 0.98983">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.151 0.189 0.238 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
