<mujoco model="bedroom_train_08">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.15 0.05" material="floor" pos="2.25 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.15 0.05" material="wall" pos="2.25 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.79 0.05 1.25" material="wall" pos="0.69 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.93 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.93 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.26 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.11 0.05 1.25" material="wall" pos="3.49 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="4.55 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.3495 2.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.783 0.696 0.5 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.939 0.915 0.899 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.598 0.313 0.277 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.783 0.696 0.5 1"/>
    </body>
    <body name="SideTable_0" pos="0.2795 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.23 0.225 0.025" pos="0 0 0.527" rgba="0.784 0.673 0.526 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.251" pos="-0.2 0 0.251" rgba="0.784 0.673 0.526 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.251" pos="0.2 0 0.251" rgba="0.784 0.673 0.526 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.18 0.01 0.06" pos="0 0.195 0.442" rgba="0.771 0.651 0.505 1"/>
    </body>
    <body name="SideTable_1" pos="2.4525 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.263 0.225 0.025" pos="0 0 0.614" rgba="0.388 0.276 0.206 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2945" pos="-0.233 0 0.2945" rgba="0.388 0.276 0.206 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2945" pos="0.233 0 0.2945" rgba="0.388 0.276 0.206 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.213 0.01 0.06" pos="0 0.195 0.529" rgba="0.554 0.389 0.221 1"/>
    </body>
    <body name="Desk_0" pos="4.19 0.9791 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.534 0.3 0.025" pos="0 0 0.725" rgba="0.422 0.302 0.167 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.504 0 0.35" rgba="0.422 0.302 0.167 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.504 0 0.35" rgba="0.422 0.302 0.167 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.484 0.01 0.06" pos="0 0.27 0.64" rgba="0.622 0.484 0.336 1"/>
    </body>
    <body name="Chair_0" pos="3.77 0.9791 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.575 0.408 0.25 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.575 0.408 0.25 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.575 0.408 0.25 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.575 0.408 0.25 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.575 0.408 0.25 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.575 0.408 0.25 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 1.5154 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.5956 0.25 0.41198" pos="0 0 0.41198" rgba="0.656 0.52 0.333 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.5656 0.006 0.11733" pos="0 0.253 0.13733" rgba="0.693 0.473 0.341 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.5656 0.006 0.11733" pos="0 0.253 0.41198" rgba="0.693 0.473 0.341 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.5656 0.006 0.11733" pos="0 0.253 0.68664" rgba="0.693 0.473 0.341 1"/>
    </body>
    <body name="LaundryHamper_0" pos="4.26 2.2436 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.729 0.634 0.484 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.3701 3.83 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.665 0.718 0.709 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="4.3437 3.85 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.896 0.918 0.883 1"/>
    </body>
    <body name="Shelf_0" pos="2.1452 4 1.4225" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.783 0.644 0.535 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="2.9962 0 1.304" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.33328 0.015 0.2864" pos="0 0.015 0.2864" rgba="0.4 0.297 0.202 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.28328 0.003 0.2364" pos="0 0.032 0.2864" rgba="0.476 0.603 0.305 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12748 0.003 0.09456" pos="-0.08498 0.036 0.34368" rgba="0.604 0.284 0.722 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08498 0.003 0.08274" pos="0.09915 0.036 0.22912" rgba="0.612 0.315 0.715 1"/>
    </body>
    <body name="Window_0" pos="4.5 2.59 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.57 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.52 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.61 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4.5 2.59 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.56 0.03 0.025" pos="0 0.07 0.63" rgba="0.604 0.584 0.637 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.604 0.584 0.637 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.604 0.584 0.637 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.604 0.584 0.637 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.604 0.584 0.637 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.604 0.584 0.637 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.54 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.604 0.584 0.637 1"/>
    </body>
    <body name="Window_1" pos="0 1.425 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.405 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.355 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.445 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="0 1.425 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.395 0.03 0.025" pos="0 0.07 0.63" rgba="0.591 0.582 0.621 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.591 0.582 0.621 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.591 0.582 0.621 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.591 0.582 0.621 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.591 0.582 0.621 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.591 0.582 0.621 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.375 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.591 0.582 0.621 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.58 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.0541 3.6324 0.5198" quat="0.08079 2e-05 -8e-05 -0.99673">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.339 0.439 0.629 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.339 0.439 0.629 1"/>
    </body>
    <body name="Pillow_1" pos="1.7336 3.6525 0.5198" quat="0.02981 -4e-05 -7e-05 -0.99956">
      <geom name="Pillow_1_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.311 0.324 0.302 1"/>
      <geom name="Pillow_1_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.311 0.324 0.302 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.2309 3.7493 0.552" quat="0.83846 -1e-05 -3e-05 -0.54497">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.181 0.22 0.186 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.181 0.22 0.186 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.912 0.872 0.787 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.3051 1.8059 0.8239" quat="0.99831 -0.00011 -1e-05 0.05818">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.178 0.157 0.215 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="4.352 1.052 0.75" quat="0.99812 0 0 -0.0613">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.623 0.33 0.67 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="BasketBall_0" pos="0.2947 1.5888 0.8238" quat="0.90267 0 0 -0.43033">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Mug_0" pos="0.406 1.972 0.8239" quat="0.57384 -9e-05 0 0.81897">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.906 0.53 0.173 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.906 0.53 0.173 1"/>
    </body>
    <body name="Candle_0" pos="2.377 3.6751 0.639" quat="0.57781 8e-05 4e-05 0.81617">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.819 0.225 0.238 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Watch_0" pos="0.2017 1.178 0.8239" quat="0.9293 0 0 0.36933">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.483 0.324 0.179 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="4.2117 1.0349 0.75" quat="0.84798 7e-05 1e-05 0.53003">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="TissueBox_0" pos="4.2747 0.7025 0.75" quat="0.23966 0 0 0.97086">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0504" pos="0 0 0.0504" rgba="0.926 0.901 0.899 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1008" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CD_1" pos="4.2189 1.3138 0.75" quat="0.99806 0 0 -0.06222">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.989 0.724 0.197 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
