<mujoco model="bedroom_test_07">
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
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.025 0.05" material="floor" pos="2.25 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.025 0.05" material="wall" pos="2.25 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.135 0.05 1.25" material="wall" pos="1.035 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.62 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.62 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.95 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.765 0.05 1.25" material="wall" pos="3.835 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.975 0.05 1.25" material="wall" pos="4.55 1.875 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.975 0.05 1.25" material="wall" pos="-0.05 1.875 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.4968 2.71 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.65 0.536 0.336 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.853 0.859 0.972 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.342 0.387 0.54 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.65 0.536 0.336 1"/>
    </body>
    <body name="SideTable_0" pos="2.6738 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.237 0.225 0.025" pos="0 0 0.581" rgba="0.549 0.372 0.202 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.278" pos="-0.207 0 0.278" rgba="0.549 0.372 0.202 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.278" pos="0.207 0 0.278" rgba="0.549 0.372 0.202 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.187 0.01 0.06" pos="0 0.195 0.496" rgba="0.782 0.648 0.472 1"/>
    </body>
    <body name="SideTable_1" pos="0.2968 3.515 0" quat="0 0 0 -1">
      <geom name="SideTable_1_g0" type="box" group="1" size="0.26 0.225 0.025" pos="0 0 0.596" rgba="0.459 0.311 0.185 1"/>
      <geom name="SideTable_1_g1" type="box" group="1" size="0.015 0.205 0.2855" pos="-0.23 0 0.2855" rgba="0.459 0.311 0.185 1"/>
      <geom name="SideTable_1_g2" type="box" group="1" size="0.015 0.205 0.2855" pos="0.23 0 0.2855" rgba="0.459 0.311 0.185 1"/>
      <geom name="SideTable_1_g3" type="box" group="1" size="0.21 0.01 0.06" pos="0 0.195 0.511" rgba="0.772 0.682 0.505 1"/>
    </body>
    <body name="Desk_0" pos="0.7781 0.31 0" quat="1 0 0 0">
      <geom name="Desk_0_g0" type="box" group="1" size="0.593 0.3 0.025" pos="0 0 0.725" rgba="0.819 0.632 0.535 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.563 0 0.35" rgba="0.819 0.632 0.535 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.563 0 0.35" rgba="0.819 0.632 0.535 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.543 0.01 0.06" pos="0 0.27 0.64" rgba="0.773 0.638 0.501 1"/>
    </body>
    <body name="Chair_0" pos="0.7781 0.73 0" quat="0 0 0 1">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.671 0.489 0.312 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.671 0.489 0.312 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.671 0.489 0.312 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.671 0.489 0.312 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.671 0.489 0.312 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.671 0.489 0.312 1"/>
    </body>
    <body name="Dresser_0" pos="4.24 1.8701 0" quat="0.70711 0 0 0.70711">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.64517 0.25 0.41711" pos="0 0 0.41711" rgba="0.804 0.69 0.483 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.61517 0.006 0.11904" pos="0 0.253 0.13904" rgba="0.456 0.28 0.2 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.61517 0.006 0.11904" pos="0 0.253 0.41711" rgba="0.456 0.28 0.2 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.61517 0.006 0.11904" pos="0 0.253 0.69519" rgba="0.456 0.28 0.2 1"/>
    </body>
    <body name="LaundryHamper_0" pos="3.9541 0.24 0" quat="1 0 0 0">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.929 0.878 0.849 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="1.3965 0 1.3128" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.793 0.678 0.492 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="0 1.0615 1.0089" quat="0.70711 0 0 -0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.3177" pos="0 0.012 0.3177" rgba="0.687 0.708 0.758 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.2877" pos="0 0.026 0.3177" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="0 3.0703 1.2446" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.47484 0.015 0.31516" pos="0 0.015 0.31516" rgba="0.793 0.703 0.413 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.42484 0.003 0.26516" pos="0 0.032 0.31516" rgba="0.633 0.442 0.658 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.19118 0.003 0.10606" pos="-0.12745 0.036 0.37819" rgba="0.595 0.275 0.715 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12745 0.003 0.0928" pos="0.14869 0.036 0.25212" rgba="0.963 0.727 0.181 1"/>
    </body>
    <body name="Window_0" pos="4.5 1.79 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.61 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.56 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.65 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="4.5 1.79 1.37" quat="0.70711 0 0 0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.6 0.03 0.025" pos="0 0.07 0.63" rgba="0.597 0.598 0.624 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.597 0.598 0.624 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.597 0.598 0.624 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.597 0.598 0.624 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.597 0.598 0.624 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.597 0.598 0.624 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.58 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.597 0.598 0.624 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.27 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.7598 3.3981 0.5198" quat="0.06194 0.0001 6e-05 0.99808">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.719 0.696 0.585 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.719 0.696 0.585 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.6276 3.542 0.606" quat="0.91851 -3e-05 -1e-05 0.3954">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.193 0.21 0.214 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.193 0.21 0.214 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.337 0.431 0.415 1"/>
    </body>
    <body name="AlarmClock_0" pos="4.263 1.8007 0.8342" quat="0.98848 -0.00011 2e-05 -0.15137">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.208 0.14 0.225 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="0.4243 0.4694 0.75" quat="0.47763 0 0 0.87856">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.933 0.46 0.185 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="TennisRacket_0" pos="1.1536 3.3717 0.52" quat="0.8021 -0.00021 0.00028 0.59719">
      <geom name="TennisRacket_0_g0" type="ellipsoid" group="1" size="0.13 0.1 0.01" pos="0.12 0 0.01" rgba="0.85 0.85 0.2 1"/>
      <geom name="TennisRacket_0_g1" type="box" group="1" size="0.12 0.012 0.01" pos="-0.1 0 0.01" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Bowl_0" pos="1.1567 0.2974 0.75" quat="0.99926 5e-05 -0.00012 -0.03842">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.848 0.174 0.182 1"/>
    </body>
    <body name="Cloth_0" pos="0.7281 0.2411 0.75" quat="0.56625 0 0 -0.82423">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1461 0.1497 0.005" pos="0 0 0.005" rgba="0.285 0.296 0.386 1"/>
    </body>
    <body name="KeyChain_0" pos="2.2113 3.4208 0.52" quat="0.33293 -5e-05 5e-05 -0.94295">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Book_0" pos="0.2079 3.5488 0.621" quat="0.99359 0 1e-05 -0.11306">
      <geom name="Book_0_g0" type="box" group="1" size="0.0701 0.1097 0.0205" pos="0 0 0.0205" rgba="0.599 0.314 0.234 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1047 0.0175" pos="0.0706 0 0.0205" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="CellPhone_0" pos="1.1037 0.4999 0.75" quat="0.89041 0 0 0.45516">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.968 0.958 0.915 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Watch_0" pos="4.047 2.2041 0.8342" quat="0.9993 0 0 0.03747">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.412 0.31 0.193 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Vase_0" pos="0.8124 3.4255 0.52" quat="0.84242 -1e-05 2e-05 0.53883">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.817 0.221 0.208 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.632 0.274 0.684 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.871 0.535 0.181 1"/>
    </body>
    <body name="TissueBox_0" pos="4.2393 1.4656 0.8342" quat="0.06149 0 0 -0.99811">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0545" pos="0 0 0.0545" rgba="0.931 0.773 0.848 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.109" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
