<mujoco model="bedroom_train_01">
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
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 1.9 0.05" material="floor" pos="2 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 1.9 0.05" material="wall" pos="2 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.25 0.05 1.25" material="wall" pos="0.15 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="0.85 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="0.85 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="1.18 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.4 0.05 1.25" material="wall" pos="2.7 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.85 0.05 1.25" material="wall" pos="4.05 1.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.96 0.9747 0" quat="0.70711 0 0 0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.68 0.531 0.349 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.944 0.908 0.889 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.728 0.636 0.587 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.68 0.531 0.349 1"/>
    </body>
    <body name="SideTable_0" pos="3.765 1.9757 0" quat="0.70711 0 0 0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.261 0.225 0.025" pos="0 0 0.529" rgba="0.789 0.644 0.535 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.252" pos="-0.231 0 0.252" rgba="0.789 0.644 0.535 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.252" pos="0.231 0 0.252" rgba="0.789 0.644 0.535 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.211 0.01 0.06" pos="0 0.195 0.444" rgba="0.414 0.276 0.159 1"/>
    </body>
    <body name="Desk_0" pos="3.0731 3.19 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.526 0.3 0.025" pos="0 0 0.725" rgba="0.78 0.66 0.497 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.496 0 0.35" rgba="0.78 0.66 0.497 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.496 0 0.35" rgba="0.78 0.66 0.497 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.476 0.01 0.06" pos="0 0.27 0.64" rgba="0.438 0.246 0.153 1"/>
    </body>
    <body name="Chair_0" pos="3.0731 2.77 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.403 0.256 0.201 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.403 0.256 0.201 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.403 0.256 0.201 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.403 0.256 0.201 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.403 0.256 0.201 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.403 0.256 0.201 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 2.6929 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.54978 0.25 0.44287" pos="0 0 0.44287" rgba="0.551 0.361 0.189 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.51978 0.006 0.12762" pos="0 0.253 0.14762" rgba="0.397 0.265 0.196 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.51978 0.006 0.12762" pos="0 0.253 0.44287" rgba="0.397 0.265 0.196 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.51978 0.006 0.12762" pos="0 0.253 0.73812" rgba="0.397 0.265 0.196 1"/>
    </body>
    <body name="LaundryHamper_0" pos="0.7928 3.26 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.531 0.539 0.575 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="FloorLamp_0" pos="0.15 1.0936 0" quat="0.70711 0 0 -0.70711">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.976 0.911 0.755 1"/>
    </body>
    <body name="Shelf_0" pos="4 0.757 1.2121" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.456 0.272 0.138 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="2.2391 0 1.2476" quat="1 0 0 0">
      <geom name="Painting_0_g0" type="box" group="1" size="0.45317 0.015 0.32498" pos="0 0.015 0.32498" rgba="0.635 0.47 0.299 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.40317 0.003 0.27498" pos="0 0.032 0.32498" rgba="0.626 0.749 0.642 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18142 0.003 0.10999" pos="-0.12095 0.036 0.38997" rgba="0.933 0.517 0.161 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12095 0.003 0.09624" pos="0.14111 0.036 0.25998" rgba="0.876 0.466 0.17 1"/>
    </body>
    <body name="Window_0" pos="0 2.21 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.69 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.64 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.73 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 2.21 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.68 0.03 0.025" pos="0 0.07 0.63" rgba="0.918 0.934 0.909 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.66 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.918 0.934 0.909 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.66 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.918 0.934 0.909 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.66 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.918 0.934 0.909 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.66 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.918 0.934 0.909 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.66 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.918 0.934 0.909 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.66 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.918 0.934 0.909 1"/>
    </body>
    <body name="Window_1" pos="2.1 3.5 0.95" quat="0 0 0 -1">
      <geom name="Window_1_g0" type="box" group="1" size="0.47 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.42 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.51 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.1 3.5 1.37" quat="0 0 0 -1">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.46 0.03 0.025" pos="0 0.07 0.63" rgba="0.854 0.819 0.682 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.854 0.819 0.682 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.854 0.819 0.682 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.854 0.819 0.682 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.854 0.819 0.682 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.854 0.819 0.682 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.44 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.854 0.819 0.682 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.5 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="3.6725 1.0286 0.5198" quat="0.70509 1e-05 0.00018 0.70911">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.272 0.3 0.354 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.272 0.3 0.354 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.1007 3.3156 0.75" quat="0.13197 0 0 -0.99125">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.796 0.668 0.387 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.796 0.668 0.387 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.944 0.894 0.932 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.8825 2.0657 0.554" quat="0.24407 -3e-05 -0.00011 0.96976">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.984 0.762 0.18 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.6734 0.477 0.52" quat="0.95547 0 0 0.29509">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.15 0.218 0.226 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Bowl_0" pos="3.7409 1.8793 0.554" quat="0.37197 0.00013 1e-05 0.92825">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.918 0.528 0.134 1"/>
    </body>
    <body name="Dumbbell_0" pos="0.3153 2.3767 0.8857" quat="0.84844 0 0 0.5293">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Pen_0" pos="0.3379 2.6532 0.8857" quat="0.9578 0 0 0.28745">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.064 0.214 0.731 1"/>
    </body>
    <body name="Cloth_0" pos="0.2349 2.9724 0.8857" quat="0.3573 0 0 0.93399">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1627 0.1016 0.0048" pos="0 0 0.0048" rgba="0.642 0.289 0.246 1"/>
    </body>
    <body name="Watch_0" pos="3.2796 3.0725 0.75" quat="0.45956 0 0 0.88815">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.425 0.325 0.165 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pencil_0" pos="3.4781 3.0492 0.75" quat="0.96196 0 0 0.27318">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.94 0.766 0.215 1"/>
    </body>
    <body name="TissueBox_0" pos="2.7894 3.2411 0.75" quat="0.96792 0 0 0.25126">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0588" pos="0 0 0.0588" rgba="0.949 0.953 0.943 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1176" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="KeyChain_0" pos="3.9642 0.7297 1.2421" quat="0.65361 6e-05 3e-05 0.75684">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Vase_0" pos="3.4669 3.264 0.75" quat="0.48977 2e-05 1e-05 -0.87185">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.296 0.509 0.632 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.592 0.301 0.663 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.986 0.774 0.162 1"/>
    </body>
    <body name="AlarmClock_1" pos="3.9278 0.8897 1.2421" quat="0.15624 4e-05 0.00012 -0.98772">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.838 0.216 0.186 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
