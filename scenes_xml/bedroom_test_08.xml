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
    <material name="floor" rgba="0.9 0.88 0.84 1"/>
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 2.15 0.05" material="floor" pos="1.875 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 2.15 0.05" material="wall" pos="1.875 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="3.8 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.415 0.05 1.25" material="wall" pos="-0.05 2.685 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 0.82 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 0.82 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.49 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.235 0.05 1.25" material="wall" pos="-0.05 0.135 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="2.0614 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.387 0.257 0.15 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.823 0.887 0.954 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.758 0.668 0.588 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.387 0.257 0.15 1"/>
    </body>
    <body name="SideTable_0" pos="3.0354 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.234 0.225 0.025" pos="0 0 0.593" rgba="0.623 0.514 0.298 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.284" pos="-0.204 0 0.284" rgba="0.623 0.514 0.298 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.284" pos="0.204 0 0.284" rgba="0.623 0.514 0.298 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.184 0.01 0.06" pos="0 0.195 0.508" rgba="0.812 0.657 0.474 1"/>
    </body>
    <body name="Desk_0" pos="3.44 2.3365 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.539 0.3 0.025" pos="0 0 0.725" rgba="0.79 0.698 0.478 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.509 0 0.35" rgba="0.79 0.698 0.478 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.509 0 0.35" rgba="0.79 0.698 0.478 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.489 0.01 0.06" pos="0 0.27 0.64" rgba="0.636 0.516 0.341 1"/>
    </body>
    <body name="Chair_0" pos="3.02 2.3365 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.561 0.397 0.236 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.561 0.397 0.236 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.561 0.397 0.236 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.561 0.397 0.236 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.561 0.397 0.236 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.561 0.397 0.236 1"/>
    </body>
    <body name="Dresser_0" pos="0.26 2.2014 0" quat="0.70711 0 0 -0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.63531 0.25 0.46889" pos="0 0 0.46889" rgba="0.803 0.693 0.495 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.60531 0.006 0.1363" pos="0 0.253 0.1563" rgba="0.694 0.495 0.319 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.60531 0.006 0.1363" pos="0 0.253 0.46889" rgba="0.694 0.495 0.319 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.60531 0.006 0.1363" pos="0 0.253 0.78149" rgba="0.694 0.495 0.319 1"/>
    </body>
    <body name="LaundryHamper_0" pos="1.7152 3.76 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.882 0.916 0.877 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.58 0.8514 0" quat="0.70711 0 0 0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.651 0.724 0.748 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="2.6095 0 1.419" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.582 0.392 0.205 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="0 2.2432 1.4804" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.46338 0.015 0.24022" pos="0 0.015 0.24022" rgba="0.834 0.732 0.368 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.41338 0.003 0.19022" pos="0 0.032 0.24022" rgba="0.678 0.637 0.479 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18602 0.003 0.07609" pos="-0.12401 0.036 0.28827" rgba="0.89 0.169 0.183 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12401 0.003 0.06658" pos="0.14468 0.036 0.19218" rgba="0.568 0.272 0.732 1"/>
    </body>
    <body name="Window_0" pos="1.895 4 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.445 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.395 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.485 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="1.895 4 1.37" quat="0 0 0 -1">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.435 0.03 0.025" pos="0 0.07 0.63" rgba="0.615 0.61 0.614 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.615 0.61 0.614 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.615 0.61 0.614 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.615 0.61 0.614 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.615 0.61 0.614 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.615 0.61 0.614 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.415 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.615 0.61 0.614 1"/>
    </body>
    <body name="Window_1" pos="3.75 2.165 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.365 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.315 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.405 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="3.75 2.165 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.355 0.03 0.025" pos="0 0.07 0.63" rgba="0.942 0.935 0.914 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.335 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.942 0.935 0.914 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.335 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.942 0.935 0.914 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.335 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.942 0.935 0.914 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.335 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.942 0.935 0.914 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.335 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.942 0.935 0.914 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.335 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.942 0.935 0.914 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.17 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="2.0123 0.359 0.5198" quat="0.99878 8e-05 -0.00014 0.04941">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.588 0.49 0.618 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.588 0.49 0.618 1"/>
    </body>
    <body name="DeskLamp_0" pos="3.1093 0.1573 0.618" quat="0.28831 3e-05 0 0.95754">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.662 0.674 0.756 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.662 0.674 0.756 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.956 0.893 0.788 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.4915 2.3879 0.75" quat="0.94526 -0.00011 -4e-05 0.32633">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.914 0.462 0.131 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="3.3351 2.5884 0.75" quat="0.70305 0 0 -0.71114">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.973 0.745 0.239 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="CreditCard_0" pos="3.4589 2.147 0.75" quat="0.85216 0 0 0.52328">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.855 0.226 0.226 1"/>
    </body>
    <body name="Laptop_0" pos="0.2413 1.9734 0.9377" quat="0.30533 3e-05 9e-05 0.95225">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.167 0.165 0.229 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.167 0.165 0.229 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="KeyChain_0" pos="2.932 0.0157 1.449" quat="0.08889 2e-05 -5e-05 0.99604">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="TissueBox_0" pos="0.2622 2.5428 0.9377" quat="0.09078 0 0 0.99587">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0507" pos="0 0 0.0507" rgba="0.927 0.831 0.822 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1014" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Bowl_0" pos="3.5178 1.9454 0.75" quat="0.25111 -0.0001 -9e-05 -0.96796">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.912 0.904 0.876 1"/>
    </body>
    <body name="Watch_0" pos="2.4407 0.4366 0.52" quat="0.87509 0 0 -0.48396">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.475 0.314 0.209 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
