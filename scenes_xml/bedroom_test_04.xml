<mujoco model="bedroom_test_04">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 0.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 1.775 0.05" material="floor" pos="2.125 1.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 1.775 0.05" material="wall" pos="2.125 1.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.625 0.05 1.25" material="wall" pos="0.525 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.6 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.6 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="1.93 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="1.15 0.05 1.25" material="wall" pos="3.2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.725 0.05 1.25" material="wall" pos="4.3 1.625 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.725 0.05 1.25" material="wall" pos="-0.05 1.625 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.8055 2.21 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.8 1.03 0.15" pos="0 0 0.17" rgba="0.752 0.647 0.511 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.77 0.98 0.1" pos="0 0.02 0.42" rgba="0.891 0.895 0.912 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.79 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.36 0.371 0.588 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.8 0.04 0.5" pos="0 -0.99 0.5" rgba="0.752 0.647 0.511 1"/>
    </body>
    <body name="SideTable_0" pos="3.8785 3.015 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.233 0.225 0.025" pos="0 0 0.568" rgba="0.662 0.476 0.307 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2715" pos="-0.203 0 0.2715" rgba="0.662 0.476 0.307 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2715" pos="0.203 0 0.2715" rgba="0.662 0.476 0.307 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.183 0.01 0.06" pos="0 0.195 0.483" rgba="0.408 0.244 0.207 1"/>
    </body>
    <body name="SideTable_1" pos="1.7335 3.015 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.571" rgba="0.511 0.387 0.202 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.273" pos="-0.202 0 0.273" rgba="0.511 0.387 0.202 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.273" pos="0.202 0 0.273" rgba="0.511 0.387 0.202 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.486" rgba="0.527 0.419 0.228 1"/>
    </body>
    <body name="Desk_0" pos="0.31 1.5478 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.53 0.3 0.025" pos="0 0 0.725" rgba="0.75 0.654 0.506 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.5 0 0.35" rgba="0.75 0.654 0.506 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.5 0 0.35" rgba="0.75 0.654 0.506 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.48 0.01 0.06" pos="0 0.27 0.64" rgba="0.439 0.311 0.13 1"/>
    </body>
    <body name="Chair_0" pos="0.73 1.5478 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.427 0.245 0.194 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.427 0.245 0.194 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.427 0.245 0.194 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.427 0.245 0.194 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.427 0.245 0.194 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.427 0.245 0.194 1"/>
    </body>
    <body name="Dresser_0" pos="2.7137 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.52122 0.25 0.47131" pos="0 0 0.47131" rgba="0.757 0.642 0.505 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.49122 0.006 0.1371" pos="0 0.253 0.1571" rgba="0.436 0.31 0.201 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.49122 0.006 0.1371" pos="0 0.253 0.47131" rgba="0.436 0.31 0.201 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.49122 0.006 0.1371" pos="0 0.253 0.78551" rgba="0.436 0.31 0.201 1"/>
    </body>
    <body name="Shelf_0" pos="0.6788 0 1.1305" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.795 0.631 0.461 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3.2769 3.25 1.2158" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.49876 0.015 0.33998" pos="0 0.015 0.33998" rgba="0.096 0.073 0.107 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.44876 0.003 0.28998" pos="0 0.032 0.33998" rgba="0.568 0.489 0.631 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.20194 0.003 0.11599" pos="-0.13463 0.036 0.40798" rgba="0.591 0.34 0.726 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.13463 0.003 0.10149" pos="0.15707 0.036 0.27199" rgba="0.293 0.703 0.374 1"/>
    </body>
    <body name="Window_0" pos="0 1.32 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.36 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.31 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.4 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.32 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.35 0.03 0.025" pos="0 0.07 0.63" rgba="0.845 0.819 0.694 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.33 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.845 0.819 0.694 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.33 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.845 0.819 0.694 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.33 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.845 0.819 0.694 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.33 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.845 0.819 0.694 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.33 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.845 0.819 0.694 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.33 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.845 0.819 0.694 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.25 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="2.7012 2.8442 0.5198" quat="0.04062 4e-05 -0.00011 -0.99917">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.899 0.893 0.89 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.899 0.893 0.89 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.3907 1.8941 0.75" quat="0.74512 0 0 0.66693">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.218 0.194 0.183 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.218 0.194 0.183 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.977 0.875 0.793 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.635 0.4088 0.9426" quat="0.96391 -0.00011 -3e-05 0.26622">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.156 0.165 0.182 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.6159 0.2489 0.9426" quat="0.99783 0 0 -0.06577">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.931 0.779 0.193 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Dumbbell_0" pos="3.2783 3.0027 0.52" quat="0.91074 0 0 -0.41298">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Box_0" pos="1.7067 3.0004 0.596" quat="0.54521 0 0 0.8383">
      <geom name="Box_0_g0" type="box" group="1" size="0.1087 0.135 0.1124" pos="0 0 0.1124" rgba="0.711 0.532 0.393 1"/>
    </body>
    <body name="BasketBall_0" pos="3.852 3.0064 0.5928" quat="0.38793 0 0 -0.92169">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="CreditCard_0" pos="0.6266 0.0621 1.1605" quat="0.05387 0 0 -0.99855">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.171 0.544 0.829 1"/>
    </body>
    <body name="Cloth_0" pos="0.2745 1.3299 0.75" quat="0.26549 0 0 0.96411">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1511 0.1475 0.0079" pos="0 0 0.0079" rgba="0.457 0.534 0.403 1"/>
    </body>
    <body name="TissueBox_0" pos="2.4461 0.3461 0.9426" quat="0.68632 0 0 -0.7273">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0515" pos="0 0 0.0515" rgba="0.864 0.822 0.821 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.103" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Vase_0" pos="2.2457 2.9497 0.52" quat="0.50423 -2e-05 2e-05 0.86357">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.875 0.207 0.169 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.201 0.557 0.889 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.945 0.729 0.174 1"/>
    </body>
    <body name="Watch_0" pos="3.0397 0.1385 0.9426" quat="0.9999 0 0 -0.01394">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.039 0.046 0.087 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="DeskLamp_1" pos="3.2439 2.759 0.52" quat="0.66431 -3e-05 2e-05 -0.74746">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.645 0.717 0.745 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.645 0.717 0.745 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.915 0.917 0.798 1"/>
    </body>
    <body name="AlarmClock_1" pos="2.8556 0.1827 0.9426" quat="0.76609 -9e-05 -7e-05 0.64274">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.191 0.525 0.815 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
