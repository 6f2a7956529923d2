<mujoco model="bedroom_train_19">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="lampshade" file="lampshade.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.025 0.05" material="floor" pos="2 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.025 0.05" material="wall" pos="2 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.22 0.05 1.25" material="wall" pos="4.05 0.12 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.05 0.79 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.03 0.79 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.985 1.12 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="1.305 0.05 1.25" material="wall" pos="4.05 2.545 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 2.4943 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.381 0.319 0.158 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.868 0.857 0.927 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.343 0.384 0.577 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.381 0.319 0.158 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 1.3833 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.271 0.225 0.025" pos="0 0 0.62" rgba="0.796 0.678 0.513 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2975" pos="-0.241 0 0.2975" rgba="0.796 0.678 0.513 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2975" pos="0.241 0 0.2975" rgba="0.796 0.678 0.513 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.221 0.01 0.06" pos="0 0.195 0.535" rgba="0.42 0.249 0.138 1"/>
    </body>
    <body name="Desk_0" pos="0.831 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.618 0.3 0.025" pos="0 0 0.725" rgba="0.442 0.271 0.19 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.588 0 0.35" rgba="0.442 0.271 0.19 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.588 0 0.35" rgba="0.442 0.271 0.19 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.568 0.01 0.06" pos="0 0.27 0.64" rgba="0.756 0.678 0.532 1"/>
    </body>
    <body name="Chair_0" pos="0.831 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.548 0.36 0.188 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.548 0.36 0.188 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.548 0.36 0.188 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.548 0.36 0.188 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.548 0.36 0.188 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.548 0.36 0.188 1"/>
    </body>
    <body name="Dresser_0" pos="3.4487 3.49 0" quat="0 0 0 -1">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.54825 0.25 0.4098" pos="0 0 0.4098" rgba="0.564 0.36 0.249 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.51825 0.006 0.1166" pos="0 0.253 0.1366" rgba="0.408 0.24 0.19 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.51825 0.006 0.1166" pos="0 0.253 0.4098" rgba="0.408 0.24 0.19 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.51825 0.006 0.1166" pos="0 0.253 0.68301" rgba="0.408 0.24 0.19 1"/>
    </body>
    <body name="FloorLamp_0" pos="1.9996 0.15 0" quat="1 0 0 0">
      <geom name="FloorLamp_0_g0" type="cylinder" group="1" size="0.14 0.015" pos="0 0 0.015" rgba="0.18 0.18 0.2 1"/>
      <geom name="FloorLamp_0_g1" type="cylinder" group="1" size="0.012 0.7" pos="0 0 0.72" rgba="0.68 0.7 0.73 1"/>
      <geom name="FloorLamp_0_g2" type="mesh" group="1" pos="0 0 1.38" mesh="lampshade" rgba="0.918 0.893 0.918 1"/>
    </body>
    <body name="Shelf_0" pos="4 1.9857 1.4627" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.789 0.672 0.507 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0 3.0813 1.2102" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.40111 0.015 0.33887" pos="0 0.015 0.33887" rgba="0.819 0.671 0.496 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.35111 0.003 0.28887" pos="0 0.032 0.33887" rgba="0.59 0.318 0.241 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.158 0.003 0.11555" pos="-0.10533 0.036 0.40664" rgba="0.197 0.558 0.871 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10533 0.003 0.1011" pos="0.12289 0.036 0.27109" rgba="0.916 0.744 0.206 1"/>
    </body>
    <body name="Window_0" pos="0.935 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.395 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.345 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.435 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0.935 3.75 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.385 0.03 0.025" pos="0 0.07 0.63" rgba="0.841 0.782 0.717 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.841 0.782 0.717 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.841 0.782 0.717 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.841 0.782 0.717 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.841 0.782 0.717 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.841 0.782 0.717 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.365 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.841 0.782 0.717 1"/>
    </body>
    <body name="LightSwitch_0" pos="4 1.44 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3769 2.571 0.5198" quat="0.75186 3e-05 -7e-05 -0.65933">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.76 0.666 0.546 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.76 0.666 0.546 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.1592 1.4761 0.645" quat="0.5071 -3e-05 -1e-05 0.86189">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.833 0.713 0.313 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.833 0.713 0.313 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.922 0.954 0.895 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.1308 3.5762 0.8196" quat="0.84617 -9e-05 -6e-05 0.53291">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.976 0.752 0.167 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.3561 0.159 0.75" quat="0.98643 0 0 -0.1642">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.942 0.787 0.187 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Laptop_0" pos="0.3498 1.9829 0.52" quat="0.60283 6e-05 -8e-05 -0.79787">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.183 0.202 0.221 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.183 0.202 0.221 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="Vase_0" pos="3.36 3.5441 0.8196" quat="0.42358 -2e-05 1e-05 0.90586">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.197 0.53 0.818 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.938 0.499 0.153 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.86 0.463 0.185 1"/>
    </body>
    <body name="Bowl_0" pos="3.6489 3.4284 0.8196" quat="0.25702 -0.0001 -9e-05 -0.96641">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.904 0.96 0.875 1"/>
    </body>
    <body name="TissueBox_0" pos="1.2516 0.307 0.75" quat="0.99424 0 0 -0.10718">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.059" pos="0 0 0.059" rgba="0.59 0.786 0.855 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.118" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Book_0" pos="0.68 0.2201 0.75" quat="0.88534 0 1e-05 0.46494">
      <geom name="Book_0_g0" type="box" group="1" size="0.085 0.1178 0.0166" pos="0 0 0.0166" rgba="0.733 0.642 0.544 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1128 0.0136" pos="0.0855 0 0.0166" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CellPhone_0" pos="0.9395 0.3875 0.75" quat="0.96685 0 0 0.25534">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.074 0.062 0.041 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="CD_1" pos="0.9337 0.1275 0.75" quat="0.97728 0 0 0.21195">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.219 0.566 0.879 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
