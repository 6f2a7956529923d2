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
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.275 0.05" material="floor" pos="2.125 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.275 0.05" material="wall" pos="2.125 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.915 0.05 1.25" material="wall" pos="4.3 0.815 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.3 2.18 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.28 2.18 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.235 2.51 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.86 0.05 1.25" material="wall" pos="4.3 3.49 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.04 1.2829 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.428 0.294 0.173 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.875 0.888 0.932 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.283 0.357 0.383 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.428 0.294 0.173 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 0.3109 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.232 0.225 0.025" pos="0 0 0.593" rgba="0.811 0.634 0.478 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.284" pos="-0.202 0 0.284" rgba="0.811 0.634 0.478 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.284" pos="0.202 0 0.284" rgba="0.811 0.634 0.478 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.182 0.01 0.06" pos="0 0.195 0.508" rgba="0.399 0.244 0.17 1"/>
    </body>
    <body name="SideTable_1" pos="0.235 2.2509 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.228 0.225 0.025" pos="0 0 0.529" rgba="0.638 0.47 0.332 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.252" pos="-0.198 0 0.252" rgba="0.638 0.47 0.332 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.252" pos="0.198 0 0.252" rgba="0.638 0.47 0.332 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.178 0.01 0.06" pos="0 0.195 0.444" rgba="0.801 0.626 0.526 1"/>
    </body>
    <body name="Desk_0" pos="1.1067 3.94 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.528 0.3 0.025" pos="0 0 0.725" rgba="0.556 0.342 0.191 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.498 0 0.35" rgba="0.556 0.342 0.191 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.498 0 0.35" rgba="0.556 0.342 0.191 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.478 0.01 0.06" pos="0 0.27 0.64" rgba="0.819 0.651 0.525 1"/>
    </body>
    <body name="Chair_0" pos="1.1067 3.52 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.647 0.47 0.333 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.647 0.47 0.333 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.647 0.47 0.333 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.647 0.47 0.333 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.647 0.47 0.333 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.647 0.47 0.333 1"/>
    </body>
    <body name="Dresser_0" pos="2.202 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.57341 0.25 0.45528" pos="0 0 0.45528" rgba="0.408 0.302 0.163 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.54341 0.006 0.13176" pos="0 0.253 0.15176" rgba="0.454 0.306 0.183 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.54341 0.006 0.13176" pos="0 0.253 0.45528" rgba="0.454 0.306 0.183 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.54341 0.006 0.13176" pos="0 0.253 0.7588" rgba="0.454 0.306 0.183 1"/>
    </body>
    <body name="LaundryHamper_0" pos="4.01 3.9141 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.934 0.872 0.905 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="2.5671 4.25 1.1977" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.765 0.67 0.504 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="1.6051 4.25 1.013" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.39004" pos="0 0.012 0.39004" rgba="0.692 0.695 0.77 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.36004" pos="0 0.026 0.39004" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Window_0" pos="0 2.585 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.535 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.485 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.575 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 2.585 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.525 0.03 0.025" pos="0 0.07 0.63" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.505 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.927 0.942 0.927 1"/>
    </body>
    <body name="Window_1" pos="3.365 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.385 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.335 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.425 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="3.365 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.375 0.03 0.025" pos="0 0.07 0.63" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.355 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.921 0.911 0.89 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.25 2.83 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.3582 1.0909 0.5198" quat="0.70884 0.00038 0.00014 -0.70537">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.695 0.652 0.59 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.695 0.652 0.59 1"/>
    </body>
    <body name="DeskLamp_0" pos="0.2019 0.2568 0.618" quat="0.97829 0 0 -0.20723">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.643 0.721 0.745 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.643 0.721 0.745 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.938 0.92 0.76 1"/>
    </body>
    <body name="AlarmClock_0" pos="0.7638 3.9337 0.75" quat="0.93964 -0.0001 -4e-05 0.34215">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.973 0.732 0.161 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="1.0703 4.0528 0.75" quat="0.7203 0 0 0.69367">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.605 0.271 0.717 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Box_0" pos="2.6079 0.3113 0.9105" quat="0.66714 0 0 0.74493">
      <geom name="Box_0_g0" type="box" group="1" size="0.1269 0.1127 0.1006" pos="0 0 0.1006" rgba="0.836 0.623 0.463 1"/>
    </body>
    <body name="Bowl_0" pos="0.2422 2.2661 0.554" quat="0.95121 2e-05 -0.00013 -0.30854">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.574 0.331 0.732 1"/>
    </body>
    <body name="TissueBox_0" pos="2.2192 0.3223 0.9105" quat="0.5119 0 0 0.85905">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.054" pos="0 0 0.054" rgba="0.901 0.834 0.831 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.108" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Vase_0" pos="0.4115 1.7447 0.52" quat="0.69208 2e-05 1e-05 -0.72182">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.876 0.182 0.218 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.919 0.748 0.181 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.171 0.581 0.867 1"/>
    </body>
    <body name="Cloth_0" pos="1.4199 3.9941 0.75" quat="0.15138 0 0 0.98848">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1413 0.1391 0.0045" pos="0 0 0.0045" rgba="0.52 0.457 0.6 1"/>
    </body>
    <body name="KeyChain_0" pos="2.7645 4.206 1.2277" quat="0.99855 -5e-05 -3e-05 0.05377">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="DeskLamp_1" pos="1.8467 0.284 0.9105" quat="0.36588 3e-05 0 0.93066">
      <geom name="DeskLamp_1_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.156 0.184 0.218 1"/>
      <geom name="DeskLamp_1_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.156 0.184 0.218 1"/>
      <geom name="DeskLamp_1_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.966 0.954 0.899 1"/>
    </body>
  </worldbody>
</mujoco>
