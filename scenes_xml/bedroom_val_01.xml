<mujoco model="bedroom_val_01">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.55 0.38 0.22 1"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="small_lampshade" file="small_lampshade.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 0.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 1.775 0.05" material="floor" pos="2.25 1.625 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 1.775 0.05" material="wall" pos="2.25 1.625 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.29 0.05 1.25" material="wall" pos="1.19 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.93 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.93 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="3.26 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.61 0.05 1.25" material="wall" pos="3.99 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.725 0.05 1.25" material="wall" pos="4.55 1.625 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 3.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.725 0.05 1.25" material="wall" pos="-0.05 1.625 1.25" euler="0 0 -1.5708"/>
    <body name="Bed_0" pos="0.8154 2.21 0" quat="0 0 0 -1">
      <geom name="Bed_0_g0" type="box" group="1" size="0.7 1.03 0.15" pos="0 0 0.17" rgba="0.439 0.28 0.199 1"/>
      <geom name="Bed_0_g1" type="box" group="1" size="0.67 0.98 0.1" pos="0 0.02 0.42" rgba="0.917 0.943 0.89 1"/>
      <geom name="Bed_0_g2" type="box" group="1" size="0.69 0.6386 0.02" pos="0 0.3708 0.53" rgba="0.746 0.643 0.588 1"/>
      <geom name="Bed_0_g3" type="box" group="1" size="0.7 0.04 0.5" pos="0 -0.99 0.5" rgba="0.439 0.28 0.199 1"/>
    </body>
    <body name="SideTable_0" pos="1.8084 3.015 0" quat="0 0 0 -1">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.253 0.225 0.025" pos="0 0 0.549" rgba="0.427 0.297 0.178 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.262" pos="-0.223 0 0.262" rgba="0.427 0.297 0.178 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.262" pos="0.223 0 0.262" rgba="0.427 0.297 0.178 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.203 0.01 0.06" pos="0 0.195 0.464" rgba="0.436 0.313 0.195 1"/>
    </body>
    <body name="Desk_0" pos="3.9104 2.94 0" quat="0 0 0 -1">
      <geom name="Desk_0_g0" type="box" group="1" size="0.578 0.3 0.025" pos="0 0 0.725" rgba="0.529 0.348 0.226 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.548 0 0.35" rgba="0.529 0.348 0.226 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.548 0 0.35" rgba="0.529 0.348 0.226 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.528 0.01 0.06" pos="0 0.27 0.64" rgba="0.664 0.486 0.316 1"/>
    </body>
    <body name="Chair_0" pos="3.9104 2.52 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.8 0.7 0.522 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.8 0.7 0.522 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.8 0.7 0.522 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.8 0.7 0.522 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.8 0.7 0.522 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.8 0.7 0.522 1"/>
    </body>
    <body name="Dresser_0" pos="1.69 0.26 0" quat="1 0 0 0">
      <geom name="Dresser_0_g0" type="box" group="1" size="0.52617 0.25 0.41841" pos="0 0 0.41841" rgba="0.42 0.243 0.136 1"/>
      <geom name="Dresser_0_g1" type="box" group="1" size="0.49617 0.006 0.11947" pos="0 0.253 0.13947" rgba="0.524 0.382 0.218 1"/>
      <geom name="Dresser_0_g2" type="box" group="1" size="0.49617 0.006 0.11947" pos="0 0.253 0.41841" rgba="0.524 0.382 0.218 1"/>
      <geom name="Dresser_0_g3" type="box" group="1" size="0.49617 0.006 0.11947" pos="0 0.253 0.69735" rgba="0.524 0.382 0.218 1"/>
    </body>
    <body name="LaundryHamper_0" pos="2.3515 3.01 0" quat="0 0 0 -1">
      <geom name="LaundryHamper_0_g0" type="cylinder" group="1" size="0.22 0.3" pos="0 0 0.3" rgba="0.88 0.925 0.893 1"/>
      <geom name="LaundryHamper_0_g1" type="cylinder" group="1" size="0.23 0.012" pos="0 0 0.6" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="4.5 2.2098 1.3638" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.672 0.514 0.316 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Mirror_0" pos="0 0.5824 1.1405" quat="0.70711 0 0 -0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.3906" pos="0 0.012 0.3906" rgba="0.671 0.676 0.703 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.3606" pos="0 0.026 0.3906" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="Painting_0" pos="3.4876 3.25 1.2367" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.40059 0.015 0.34137" pos="0 0.015 0.34137" rgba="0.629 0.461 0.354 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.35059 0.003 0.29137" pos="0 0.032 0.34137" rgba="0.377 0.603 0.452 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.15777 0.003 0.11655" pos="-0.10518 0.036 0.40964" rgba="0.885 0.201 0.226 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10518 0.003 0.10198" pos="0.12271 0.036 0.2731" rgba="0.171 0.516 0.812 1"/>
    </body>
    <body name="Window_0" pos="0 1.69 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.64 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.59 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.68 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Blinds_0" pos="0 1.69 1.37" quat="0.70711 0 0 -0.70711">
      <geom name="Blinds_0_g0" type="box" group="1" size="0.63 0.03 0.025" pos="0 0.07 0.63" rgba="0.596 0.597 0.609 1"/>
      <geom name="Blinds_0_g1" type="box" group="1" size="0.61 0.022 0.012" pos="0 0.07 0.59" euler="0.35 0 0" rgba="0.596 0.597 0.609 1"/>
      <geom name="Blinds_0_g2" type="box" group="1" size="0.61 0.022 0.012" pos="0 0.07 0.49333" euler="0.35 0 0" rgba="0.596 0.597 0.609 1"/>
      <geom name="Blinds_0_g3" type="box" group="1" size="0.61 0.022 0.012" pos="0 0.07 0.39667" euler="0.35 0 0" rgba="0.596 0.597 0.609 1"/>
      <geom name="Blinds_0_g4" type="box" group="1" size="0.61 0.022 0.012" pos="0 0.07 0.3" euler="0.35 0 0" rgba="0.596 0.597 0.609 1"/>
      <geom name="Blinds_0_g5" type="box" group="1" size="0.61 0.022 0.012" pos="0 0.07 0.20333" euler="0.35 0 0" rgba="0.596 0.597 0.609 1"/>
      <geom name="Blinds_0_g6" type="box" group="1" size="0.61 0.022 0.012" pos="0 0.07 0.10667" euler="0.35 0 0" rgba="0.596 0.597 0.609 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.58 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Pillow_0" pos="0.8316 2.8954 0.5198" quat="0.07621 0 -1e-05 -0.99709">
      <geom name="Pillow_0_g0" type="ellipsoid" group="1" size="0.3 0.2 0.07" pos="0 0 0.07" rgba="0.917 0.968 0.902 1"/>
      <geom name="Pillow_0_g1" type="box" group="1" size="0.24 0.15 0.045" pos="0 0 0.07" rgba="0.917 0.968 0.902 1"/>
    </body>
    <body name="DeskLamp_0" pos="4.2946 2.8105 0.75" quat="0.97481 0 -3e-05 -0.22303">
      <geom name="DeskLamp_0_g0" type="cylinder" group="1" size="0.08 0.012" pos="0 0 0.012" rgba="0.142 0.16 0.187 1"/>
      <geom name="DeskLamp_0_g1" type="cylinder" group="1" size="0.01 0.15" pos="0 0 0.17" rgba="0.142 0.16 0.187 1"/>
      <geom name="DeskLamp_0_g2" type="mesh" group="1" pos="0 0 0.26" mesh="small_lampshade" rgba="0.961 0.923 0.903 1"/>
    </body>
    <body name="AlarmClock_0" pos="1.3777 0.2683 0.8368" quat="0.99988 -0.00011 0 0.01579">
      <geom name="AlarmClock_0_g0" type="cylinder" group="1" size="0.055 0.025" pos="0 0 0.065" euler="1.5708 0 0" rgba="0.616 0.298 0.731 1"/>
      <geom name="AlarmClock_0_g1" type="cylinder" group="1" size="0.045 0.002" pos="0 0.026 0.065" euler="1.5708 0 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="AlarmClock_0_g2" type="sphere" group="1" size="0.018" pos="-0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g3" type="sphere" group="1" size="0.018" pos="0.035 0 0.115" rgba="0.68 0.7 0.73 1"/>
      <geom name="AlarmClock_0_g4" type="box" group="1" size="0.045 0.015 0.006" pos="0 0 0.006" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CD_0" pos="4.0757 2.8392 0.75" quat="0.16515 0 0 0.98627">
      <geom name="CD_0_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.226 0.547 0.829 1"/>
      <geom name="CD_0_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_0_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="KeyChain_0" pos="4.4673 1.902 1.3938" quat="0.6098 4e-05 -9e-05 -0.79256">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Cloth_0" pos="3.7054 2.9719 0.75" quat="0.22771 0 0 0.97373">
      <geom name="Cloth_0_g0" type="box" group="1" size="0.1687 0.1449 0.0066" pos="0 0 0.0066" rgba="0.706 0.628 0.516 1"/>
    </body>
    <body name="Vase_0" pos="1.948 0.3531 0.8368" quat="0.88321 -1e-05 2e-05 0.46897">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.292 0.696 0.36 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.839 0.198 0.232 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.333 0.709 0.389 1"/>
    </body>
    <body name="BasketBall_0" pos="1.7459 2.9678 0.5738" quat="0.65967 0 0 0.75155">
      <geom name="BasketBall_0_g0" type="sphere" group="1" size="0.12" pos="0 0 0.12" rgba="0.85 0.45 0.15 1"/>
    </body>
    <body name="Box_0" pos="1.6771 0.159 0.8368" quat="0.09645 0 0 0.99534">
      <geom name="Box_0_g0" type="box" group="1" size="0.1267 0.0884 0.0838" pos="0 0 0.0838" rgba="0.721 0.587 0.35 1"/>
    </body>
    <body name="Dumbbell_0" pos="1.651 0.4155 0.8368" quat="0.05386 0 0 0.99855">
      <geom name="Dumbbell_0_g0" type="cylinder" group="1" size="0.04 0.025" pos="-0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g1" type="cylinder" group="1" size="0.04 0.025" pos="0.08 0 0.04" euler="0 1.5708 0" rgba="0.18 0.18 0.2 1"/>
      <geom name="Dumbbell_0_g2" type="cylinder" group="1" size="0.012 0.06" pos="0 0 0.04" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mug_0" pos="4.3867 3.0874 0.75" quat="0.29942 -9e-05 0.0001 0.95412">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.862 0.161 0.165 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.862 0.161 0.165 1"/>
    </body>
    <body name="Candle_0" pos="4.4699 2.4695 1.3938" quat="0.79402 0.0001 1e-05 0.60789">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.939 0.778 0.465 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CD_1" pos="1.2812 2.8241 0.52" quat="0.80811 0 0 0.58903">
      <geom name="CD_1_g0" type="box" group="1" size="0.071 0.063 0.005" pos="0 0 0.005" rgba="0.976 0.754 0.238 1"/>
      <geom name="CD_1_g1" type="cylinder" group="1" size="0.058 0.0008" pos="0 0 0.0108" rgba="0.82 0.84 0.88 1"/>
      <geom name="CD_1_g2" type="cylinder" group="1" size="0.012 0.001" pos="0 0 0.0112" rgba="0.3 0.3 0.32 1"/>
    </body>
  </worldbody>
</mujoco>
