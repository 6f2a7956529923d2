<mujoco model="bedroom_train_09">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.425 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.325 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.525 2.275 0.05" material="floor" pos="2.375 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.525 2.275 0.05" material="wall" pos="2.375 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.475 0.05 1.25" material="wall" pos="2.375 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="4.8 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.285 0.05 1.25" material="wall" pos="4.565 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.83 3.05 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.83 3.03 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="3.5 2.985 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.19 0.05 1.25" material="wall" pos="3.19 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.05 3.675 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 2.1998 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.551 0.394 0.197 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.914 0.947 0.927 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.703 0.644 0.543 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.551 0.394 0.197 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 1.2218 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.238 0.225 0.025" pos="0 0 0.546" rgba="0.511 0.396 0.201 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2605" pos="-0.208 0 0.2605" rgba="0.511 0.396 0.201 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2605" pos="0.208 0 0.2605" rgba="0.511 0.396 0.201 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.188 0.01 0.06" pos="0 0.195 0.461" rgba="0.641 0.507 0.34 1"/>
    </body>
    <body name="SideTable_1" pos="0.235 3.2058 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.266 0.225 0.025" pos="0 0 0.545" rgba="0.58 0.347 0.202 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.26" pos="-0.236 0 0.26" rgba="0.58 0.347 0.202 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.26" pos="0.236 0 0.26" rgba="0.58 0.347 0.202 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.216 0.01 0.06" pos="0 0.195 0.46" rgba="0.817 0.678 0.491 1"/>
    </body>
    <body name="Desk_0" pos="4.44 0.6581 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.52 0.3 0.025" pos="0 0 0.725" rgba="0.797 0.63 0.501 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.49 0 0.35" rgba="0.797 0.63 0.501 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.49 0 0.35" rgba="0.797 0.63 0.501 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.47 0.01 0.06" pos="0 0.27 0.64" rgba="0.562 0.391 0.185 1"/>
    </body>
    <body name="Chair_0" pos="4.02 0.6581 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.561 0.373 0.188 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.561 0.373 0.188 1"/>
    </body>
    <body name="Dresser_0" pos="2.9306 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.52353 0.25 0.46871" pos="0 0 0.46871" rgba="0.585 0.413 0.228 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.49353 0.006 0.13624" pos="0 0.253 0.15624" rgba="0.568 0.407 0.206 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.49353 0.006 0.13624" pos="0 0.253 0.46871" rgba="0.568 0.407 0.206 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.49353 0.006 0.13624" pos="0 0.253 0.78119" rgba="0.568 0.407 0.206 1"/>
    </body>
    <body name="LaundryHamper_0" pos="2.76 3.2625 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.915 0.893 0.902 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.7103 4.1 0" quat="0 0 0 -1">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.944 0.967 0.948 1"/>
    </body>
    <body name="Shelf_0" pos="2.4388 0 1.171" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.76 0.62 0.509 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="1.7206 4.25 1.2051" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.30022" pos="0 0.012 0.30022" rgba="0.644 0.666 0.693 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.27022" pos="0 0.026 0.30022" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="0.5291 0 1.3748" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.43443 0.015 0.32682" pos="0 0.015 0.32682" rgba="0.793 0.691 0.409 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.38443 0.003 0.27682" pos="0 0.032 0.32682" rgba="0.406 0.526 0.329 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.17299 0.003 0.11073" pos="-0.11533 0.036 0.39218" rgba="0.812 0.169 0.164 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.11533 0.003 0.09689" pos="0.13455 0.036 0.26145" rgba="0.954 0.748 0.171 1"/>
    </body>
    <body name="Window_0" pos="4.75 1.015 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.595 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.545 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.635 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4.75 1.015 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.585 0.03 0.025" pos="0 0.07 0.63" rgba="0.613 0.597 0.634 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.613 0.597 0.634 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.613 0.597 0.634 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.613 0.597 0.634 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.613 0.597 0.634 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.613 0.597 0.634 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.565 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.613 0.597 0.634 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.18 3 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3519 2.4724 0.5198" quat="0.72425 2e-05 -8e-05 -0.68954">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.554 0.448 0.63 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.554 0.448 0.63 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.2898 3.232 0.57" quat="0.99518 1e-05 -4e-05 0.09806">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.158 0.212 0.167 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.158 0.212 0.167 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.915 0.868 0.797 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.2367 1.2476 0.571" quat="0.77934 -9e-05 7e-05 -0.6266">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.939 0.724 0.196 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.4201 1.9551 0.52" quat="0.93155 0 0 0.36361">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.18 0.157 0.183 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Box_0" pos="2.7997 0.2836 0.9374" quat="0.22947 0 0 -0.97331">
      <geom name="Box_0_g0" type="box" group="1" size="0.1304 0.1072 0.1027" pos="0 0 0.1027" rgba="0.79 0.65 0.452 1"/>
    </body>
    <body name="Vase_0" pos="4.4143 0.8029 0.75" quat="0.53584 2e-05 1e-05 -0.84432">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.321 0.491 0.604 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.203 0.556 0.865 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.956 0.742 0.198 1"/>
    </body>
    <body name="Book_0" pos="4.4478 0.4255 0.75" quat="0.87799 0 0 -0.47869">
      <geom name="Book_0_g0" type="box" group="1" size="0.0988 0.1141 0.0241" pos="0 0 0.0241" rgba="0.409 0.537 0.429 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1091 0.0211" pos="0.0993 0 0.0241" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CellPhone_0" pos="3.2733 0.2291 0.9374" quat="0.09429 0 0 -0.99554">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.092 0.056 0.049 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Pencil_0" pos="0.3244 1.366 0.571" quat="0.06051 0 0 -0.99817">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.968 0.797 0.239 1"/>
    </body>
    <body name="Pen_0" pos="2.4831 0.0864 1.2009" quat="0.70314 -0.00054 -0.00114 0.71105">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.064 0.084 0.058 1"/>
    </body>
    <body name="Candle_0" pos="3.2025 0.3698 0.9374" quat="0.59168 4e-05 -6e-05 0.80617">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.785 0.183 0.179 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="AlarmClock_1" pos="0.2424 3.0681 0.57" quat="0.01516 0 0.00011 -0.99989">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.214 0.529 0.877 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
