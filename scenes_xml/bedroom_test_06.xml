<mujoco model="bedroom_test_06">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.2 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.8 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.15 2.15 0.05" material="floor" pos="2 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.15 2.15 0.05" material="wall" pos="2 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.85 0.05 1.25" material="wall" pos="4.05 0.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.05 2.05 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.03 2.05 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.985 2.38 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.8 0.05 1.25" material="wall" pos="4.05 3.3 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.1 0.05 1.25" material="wall" pos="2 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="0.7355 2.96 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.428 0.294 0.173 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.875 0.888 0.932 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.283 0.357 0.383 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.428 0.294 0.173 1"/>
    </body>
    <body name="SideTable_0" pos="1.7115 3.765 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.236 0.225 0.025" pos="0 0 0.559" rgba="0.399 0.244 0.17 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.267" pos="-0.206 0 0.267" rgba="0.399 0.244 0.17 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.267" pos="0.206 0 0.267" rgba="0.399 0.244 0.17 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.186 0.01 0.06" pos="0 0.195 0.474" rgba="0.568 0.357 0.241 1"/>
    </body>
    <body name="Desk_0" pos="3.69 0.8904 0" quat="0.70711 0 0 0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.505 0.3 0.025" pos="0 0 0.725" rgba="0.819 0.651 0.525 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.475 0 0.35" rgba="0.819 0.651 0.525 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.475 0 0.35" rgba="0.819 0.651 0.525 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.455 0.01 0.06" pos="0 0.27 0.64" rgba="0.408 0.274 0.146 1"/>
    </body>
    <body name="Chair_0" pos="3.27 0.8904 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.553 0.401 0.219 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.553 0.401 0.219 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.553 0.401 0.219 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.553 0.401 0.219 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.553 0.401 0.219 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.553 0.401 0.219 1"/>
    </body>
    <body name="Dresser_0" pos="2.0693 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.60438 0.25 0.42629" pos="0 0 0.42629" rgba="0.543 0.414 0.246 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.57438 0.006 0.1221" pos="0 0.253 0.1421" rgba="0.793 0.659 0.479 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.57438 0.006 0.1221" pos="0 0.253 0.42629" rgba="0.793 0.659 0.479 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.57438 0.006 0.1221" pos="0 0.253 0.71048" rgba="0.793 0.659 0.479 1"/>
    </body>
    <body name="LaundryHamper_0" pos="3.76 3.671 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.934 0.872 0.905 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="2.411 4 1.1977" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.765 0.67 0.504 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="1.5167 4 1.013" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.39004" pos="0 0.012 0.39004" rgba="0.692 0.695 0.77 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.36004" pos="0 0.026 0.39004" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="0 2.405 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.535 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.485 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.575 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 2.405 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.525 0.03 0.025" pos="0 0.07 0.63" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
    </body>
    <body name="Window_1" pos="3.125 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.385 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.335 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.425 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="3.125 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.375 0.03 0.025" pos="0 0.07 0.63" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
    </body>
    <body name="LightSwitch_0" pos="4 2.7 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.675 3.5924 0.5197" quat="0.00246 0.00016 -8e-05 -1">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.695 0.652 0.59 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.695 0.652 0.59 1"/>
    </body>
    <body name="DeskLamp_0" pos="1.6741 3.715 0.5837" quat="0.97829 -1e-05 0 -0.20723">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.643 0.721 0.745 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.643 0.721 0.745 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.938 0.92 0.76 1"/>
    </body>
    <body name="AlarmClock_0" pos="3.7823 0.9232 0.7497" quat="0.91365 -6e-05 -3e-05 0.40651">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.973 0.732 0.161 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.0159 0.3663 0.8523" quat="0.99497 0 0 0.10021">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.58 0.297 0.723 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Pencil_0" pos="2.4838 0.3732 0.8523" quat="0.84712 0 0 0.5314">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.982 0.781 0.239 1"/>
    </body>
    <body name="KeyChain_0" pos="3.621 0.5373 0.7497" quat="0.99231 3e-05 -2e-05 -0.12379">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Bowl_0" pos="3.6446 1.1593 0.7497" quat="0.93454 6e-05 -5e-05 0.35585">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.934 0.481 0.129 1"/>
    </body>
    <body name="Cloth_0" pos="1.1824 3.748 0.5197" quat="0.99928 0 0 0.03783">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1397 0.126 0.0075" pos="0 0 0.0075" rgba="0.746 0.642 0.568 1"/>
    </body>
    <body name="CreditCard_0" pos="3.9048 0.9247 0.7497" quat="0.05777 0 0 0.99833">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.885 0.481 0.134 1"/>
    </body>
    <body name="CellPhone_0" pos="3.8558 0.5123 0.7497" quat="0.79436 0 0 -0.60745">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.94 0.906 0.944 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Box_0" pos="1.711 0.2357 0.8523" quat="0.16814 0 0 -0.98576">
      <geom name="Box_0_g0" type="box" group="1" size="0.1759 0.0968 0.1181" pos="0 0 0.1181" rgba="0.775 0.666 0.448 1"/>
    </body>
    <body name="TeddyBear_0" pos="3.7676 0.6972 0.7497" quat="0.96607 0 0 0.25829">
      <geom name="TeddyBear_0_g0" type="ellipsoid" group="1" size="0.08 0.07 0.09" pos="0 0 0.09" rgba="0.614 0.404 0.247 1"/>
      <geom name="TeddyBear_0_g1" type="sphere" group="1" size="0.06" pos="0 0 0.22" rgba="0.614 0.404 0.247 1"/>
      <geom name="TeddyBear_0_g2" type="sphere" group="1" size="0.022" pos="-0.045 0 0.27" rgba="0.614 0.404 0.247 1"/>
      <geom name="TeddyBear_0_g3" type="sphere" group="1" size="0.022" pos="0.045 0 0.27" rgba="0.614 0.404 0.247 1"/>
    </body>
    <body name="TissueBox_0" pos="2.33 0.2051 0.8523" quat="0.62653 0 0 -0.77939">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0515" pos="0 0 0.0515" rgba="0.906 0.934 0.928 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.103" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Watch_0" pos="1.8527 3.848 0.5837" quat="0.99996 0 0 -0.00894">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.659 0.698 0.762 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="AlarmClock_1" pos="1.0749 3.5506 0.5197" quat="0.98367 -6e-05 -1e-05 0.17999">
      <geom name="AlarmClock_1_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.186 0.186 0.22 1"/>
      <geom name="AlarmClock_1_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_1_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_1_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_1" pos="0.237 3.6079 0.5197" quat="0.74204 0 0 -0.67036">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.86 0.238 0.191 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
