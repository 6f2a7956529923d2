<mujoco model="bedroom_test_00">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.275 0.05" material="floor" pos="2.25 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.275 0.05" material="wall" pos="2.25 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.6 0.05 1.25" material="wall" pos="4.55 1.5 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.925 3.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.675 0.05 1.25" material="wall" pos="3.3 3.675 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="0.995 0.05 1.25" material="wall" pos="2.355 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel4_0" type="box" size="0.45 0.05 0.225" material="wall" pos="0.91 4.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door4_0" type="box" size="0.45 0.02 1.025" material="door" pos="0.91 4.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle4_0" type="box" size="0.06 0.02 0.012" pos="0.58 4.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall4_1" type="box" size="0.28 0.05 1.25" material="wall" pos="0.18 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="2.225 0.05 1.25" material="wall" pos="-0.05 2.125 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="1.1974 1.04 0" quat="1 0 0 0">
      <geom name="Bed_0_g0" type="box" group="1" size="0.9 1.03 0.15" pos="0 0 0.17" rgba="0.552 0.419 0.241 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.87 0.98 0.1" pos="0 0.02 0.42" rgba="0.847 0.86 0.926 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.89 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.302 0.329 0.366 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.9 0.04 0.5" pos="0 -0.99 0.5" rgba="0.552 0.419 0.241 1"/>
    </body>
    <body name="SideTable_0" pos="2.3674 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.23 0.225 0.025" pos="0 0 0.615" rgba="0.532 0.407 0.192 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.295" pos="-0.2 0 0.295" rgba="0.532 0.407 0.192 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.295" pos="0.2 0 0.295" rgba="0.532 0.407 0.192 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.18 0.01 0.06" pos="0 0.195 0.53" rgba="0.553 0.348 0.198 1"/>
    </body>
    <body name="Desk_0" pos="2.552 3.94 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.582 0.3 0.025" pos="0 0 0.725" rgba="0.771 0.684 0.463 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.552 0 0.35" rgba="0.771 0.684 0.463 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.552 0 0.35" rgba="0.771 0.684 0.463 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.532 0.01 0.06" pos="0 0.27 0.64" rgba="0.52 0.348 0.237 1"/>
    </body>
    <body name="Chair_0" pos="2.552 3.52 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.542 0.377 0.233 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.542 0.377 0.233 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.542 0.377 0.233 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.542 0.377 0.233 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.542 0.377 0.233 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.542 0.377 0.233 1"/>
    </body>
    <body name="LaundryHamper_0" pos="4.26 2.6627 0" quat="0.70711 0 0 0.70711">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.887 0.93 0.909 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="4.5 2.0758 1.2226" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.765 0.629 0.529 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Painting_0" pos="3.25 3.457 1.2683" quat="0.70711 0 0 0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.32971 0.015 0.32237" pos="0 0.015 0.32237" rgba="0.574 0.397 0.256 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.27971 0.003 0.27237" pos="0 0.032 0.32237" rgba="0.398 0.482 0.412 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.12587 0.003 0.10895" pos="-0.08391 0.036 0.38685" rgba="0.889 0.518 0.189 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.08391 0.003 0.09533" pos="0.0979 0.036 0.2579" rgba="0.635 0.263 0.665 1"/>
    </body>
    <body name="Window_0" pos="0 2.235 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.555 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.505 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.595 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 2.235 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.545 0.03 0.025" pos="0 0.07 0.63" rgba="0.842 0.794 0.708 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.842 0.794 0.708 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.842 0.794 0.708 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.842 0.794 0.708 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.842 0.794 0.708 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.842 0.794 0.708 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.525 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.842 0.794 0.708 1"/>
    </body>
    <body name="Window_1" pos="2.86 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.49 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.44 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.53 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_1" pos="2.86 0 1.37" quat="1 0 0 0">
      <geom name="Blinds_1_g0" type="box" group="1" size="0.48 0.03 0.025" pos="0 0.07 0.63" rgba="0.603 0.604 0.618 1"/>
      <geom name="Blinds_1_g1" type="box" group="1" size="0.46 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.603 0.604 0.618 1"/>
      <geom name="Blinds_1_g2" type="box" group="1" size="0.46 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.603 0.604 0.618 1"/>
      <geom name="Blinds_1_g3" type="box" group="1" size="0.46 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.603 0.604 0.618 1"/>
      <geom name="Blinds_1_g4" type="box" group="1" size="0.46 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.603 0.604 0.618 1"/>
      <geom name="Blinds_1_g5" type="box" group="1" size="0.46 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.603 0.604 0.618 1"/>
      <geom name="Blinds_1_g6" type="box" group="1" size="0.46 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.603 0.604 0.618 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.26 4.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="1.4769 0.3872 0.5197" quat="0.9975 0.00023 0.00018 -0.0707">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.704 0.662 0.514 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.704 0.662 0.514 1"/>
    </body>
    <body name="DeskLamp_0" pos="2.2707 3.9794 0.7497" quat="0.65616 0 0 -0.75462">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.811 0.723 0.373 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.811 0.723 0.373 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.323 0.476 0.428 1"/>
    </body>
    <body name="AlarmClock_0" pos="2.9724 4.0151 0.7497" quat="0.54036 -3e-05 -5e-05 0.84143">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.292 0.735 0.34 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="2.6533 4.0776 0.7497" quat="0.99769 0 0 0.06788">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.172 0.532 0.873 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="Vase_0" pos="0.7884 0.2413 0.5197" quat="0.97431 1e-05 1e-05 -0.2252">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.564 0.278 0.737 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.814 0.205 0.171 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.926 0.54 0.18 1"/>
    </body>
    <body name="Box_0" pos="2.4023 0.2333 0.6397" quat="0.72432 0 0 -0.68946">
      <geom name="Box_0_g0" type="box" group="1" size="0.1558 0.1067 0.1162" pos="0 0 0.1162" rgba="0.827 0.688 0.458 1"/>
    </body>
    <body name="Pen_0" pos="4.4667 2.216 1.2523" quat="0.6787 0 0 0.73441">
      <geom name="Pen_0_g0" type="box" group="1" size="0.07 0.005 0.005" pos="0 0 0.005" rgba="0.79 0.067 0.077 1"/>
    </body>
    <body name="TissueBox_0" pos="2.9079 3.8279 0.7497" quat="0.17676 0 0 -0.98425">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0506" pos="0 0 0.0506" rgba="0.95 0.952 0.878 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1012" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pencil_0" pos="0.9723 0.3632 0.5197" quat="0.62217 0 0 0.78288">
      <geom name="Pencil_0_g0" type="box" group="1" size="0.085 0.004 0.004" pos="0 0 0.004" rgba="0.946 0.838 0.234 1"/>
    </body>
    <body name="CreditCard_0" pos="2.2889 3.7809 0.7497" quat="0.99671 0 0 -0.08103">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.195 0.538 0.833 1"/>
    </body>
    <body name="Bowl_0" pos="0.5359 0.4473 0.5197" quat="0.30748 -6e-05 -5e-05 -0.95155">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.321 0.663 0.384 1"/>
    </body>
    <body name="CellPhone_0" pos="1.057 0.5491 0.5197" quat="0.72959 0 0 0.68388">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.086 0.079 0.117 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="KeyChain_0" pos="1.0408 0.4267 0.5197" quat="0.99789 3e-05 -1e-05 0.06486">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
  </worldbody>
</mujoco>
