<mujoco model="living_room_test_03">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="plant_pot" file="plant_pot.obj"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.5 1.275 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.5 2.975 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.65 2.275 0.05" material="floor" pos="2.5 2.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.65 2.275 0.05" material="wall" pos="2.5 2.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.6 0.05 1.25" material="wall" pos="2.5 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.225 0.05 1.25" material="wall" pos="5.05 2.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.6 0.05 1.25" material="wall" pos="2.5 4.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.23 0.05 1.25" material="wall" pos="-0.05 4.12 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 3.44 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 3.44 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 3.11 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="1.545 0.05 1.25" material="wall" pos="-0.05 1.445 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="3.5631 0.44 0" quat="1 0 0 0">
      <geom name="Sofa_0_g0" type="box" group="1" size="0.9287 0.43 0.2" pos="0 0 0.2" rgba="0.435 0.354 0.518 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.8287 0.33 0.06" pos="0 0.08 0.46" rgba="0.531 0.431 0.631 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="0.9287 0.09 0.2" pos="0 -0.34 0.6" rgba="0.435 0.354 0.518 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.8787 0 0.52" rgba="0.435 0.354 0.518 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.8787 0 0.52" rgba="0.435 0.354 0.518 1"/>
    </body>
    <body name="CoffeeTable_0" pos="3.5631 1.626 0" quat="1 0 0 0">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.506 0.306 0.025" pos="0 0 0.395" rgba="0.742 0.693 0.491 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.446 -0.246 0.185" rgba="0.742 0.693 0.491 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.446 0.246 0.185" rgba="0.742 0.693 0.491 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.446 -0.246 0.185" rgba="0.742 0.693 0.491 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.446 0.246 0.185" rgba="0.742 0.693 0.491 1"/>
    </body>
    <body name="TVStand_0" pos="2.3627 4.02 0" quat="0 0 0 -1">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.76095 0.22 0.25" pos="0 0 0.25" rgba="0.429 0.259 0.193 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.73095 0.006 0.105" pos="0 0.223 0.125" rgba="0.555 0.348 0.181 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.73095 0.006 0.105" pos="0 0.223 0.375" rgba="0.555 0.348 0.181 1"/>
    </body>
    <body name="ArmChair_0" pos="1.4918 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.44596 0.43 0.2" pos="0 0 0.2" rgba="0.26 0.26 0.298 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.34596 0.33 0.06" pos="0 0.08 0.46" rgba="0.318 0.317 0.363 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.44596 0.09 0.2" pos="0 -0.34 0.6" rgba="0.26 0.26 0.298 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.39596 0 0.52" rgba="0.26 0.26 0.298 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.39596 0 0.52" rgba="0.26 0.26 0.298 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="4.81 1.1889 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.45338 0 0.9" rgba="0.787 0.692 0.497 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.45338 0 0.9" rgba="0.787 0.692 0.497 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.46838 0.01 0.9" pos="0 -0.17 0.9" rgba="0.63 0.553 0.398 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.43838 0.17 0.015" pos="0 0.01 0.04" rgba="0.787 0.692 0.497 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.43838 0.17 0.015" pos="0 0.01 0.5" rgba="0.787 0.692 0.497 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.43838 0.17 0.015" pos="0 0.01 0.95" rgba="0.787 0.692 0.497 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.43838 0.17 0.015" pos="0 0.01 1.4" rgba="0.787 0.692 0.497 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.43838 0.17 0.015" pos="0 0.01 1.78" rgba="0.787 0.692 0.497 1"/>
    </body>
    <body name="SideTable_0" pos="0.235 2.3114 0" quat="0.70711 0 0 -0.70711">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.244 0.225 0.025" pos="0 0 0.54" rgba="0.445 0.283 0.196 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.2575" pos="-0.214 0 0.2575" rgba="0.445 0.283 0.196 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.2575" pos="0.214 0 0.2575" rgba="0.445 0.283 0.196 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.194 0.01 0.06" pos="0 0.195 0.455" rgba="0.797 0.623 0.471 1"/>
    </body>
    <body name="HousePlant_0" pos="4.77 2.8302 0" quat="0.70711 0 0 0.70711">
      <geom name="HousePlant_0_g0" type="mesh" group="1" pos="0 0 0" mesh="plant_pot" rgba="0.187 0.152 0.195 1"/>
      <geom name="HousePlant_0_g1" type="ellipsoid" group="1" size="0.22 0.22 0.3" pos="0 0 0.55" rgba="0.307 0.589 0.276 1"/>
      <geom name="HousePlant_0_g2" type="ellipsoid" group="1" size="0.16 0.16 0.22" pos="0.06 0.04 0.85" rgba="0.307 0.589 0.276 1"/>
    </body>
    <body name="GarbageCan_0" pos="3.918 4.08 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.66 0.703 0.74 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Desk_0" pos="0.31 1.2555 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.65 0.3 0.025" pos="0 0 0.725" rgba="0.779 0.668 0.496 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.62 0 0.35" rgba="0.779 0.668 0.496 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.62 0 0.35" rgba="0.779 0.668 0.496 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.6 0.01 0.06" pos="0 0.27 0.64" rgba="0.416 0.246 0.149 1"/>
    </body>
    <body name="Ottoman_0" pos="1.7816 2.724 0" quat="-0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.259 0.302 0.281 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.305 0.355 0.331 1"/>
    </body>
    <body name="Painting_0" pos="1.8222 4.25 1.4164" quat="0 0 0 -1">
      <geom name="Painting_0_g0" type="box" group="1" size="0.46687 0.015 0.25659" pos="0 0.015 0.25659" rgba="0.764 0.718 0.382 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.41687 0.003 0.20659" pos="0 0.032 0.25659" rgba="0.431 0.489 0.418 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.18759 0.003 0.08264" pos="-0.12506 0.036 0.30791" rgba="0.264 0.729 0.315 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.12506 0.003 0.07231" pos="0.14591 0.036 0.20527" rgba="0.945 0.754 0.239 1"/>
    </body>
    <body name="Painting_1" pos="0.8173 0 1.4924" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.32024 0.015 0.326" pos="0 0.015 0.326" rgba="0.689 0.528 0.32 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.27024 0.003 0.276" pos="0 0.032 0.326" rgba="0.232 0.449 0.624 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.12161 0.003 0.1104" pos="-0.08107 0.036 0.3912" rgba="0.932 0.777 0.223 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08107 0.003 0.0966" pos="0.09458 0.036 0.2608" rgba="0.923 0.714 0.17 1"/>
    </body>
    <body name="Painting_2" pos="0 0.5911 1.3664" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_2_g0" type="box" group="1" size="0.32173 0.015 0.24964" pos="0 0.015 0.24964" rgba="0.818 0.666 0.438 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.27173 0.003 0.19964" pos="0 0.032 0.24964" rgba="0.308 0.376 0.483 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.12228 0.003 0.07985" pos="-0.08152 0.036 0.29956" rgba="0.932 0.784 0.2 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.08152 0.003 0.06987" pos="0.09511 0.036 0.19971" rgba="0.291 0.674 0.367 1"/>
    </body>
    <body name="Window_0" pos="3.1 4.25 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.62 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.57 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.66 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 2.79 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="2.193 4.0099 0.4997" quat="0.0082 0 2e-05 0.99997">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.4248 0.025 0.24639" pos="0 -0.02 0.38639" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.4048 0.004 0.22639" pos="0 0.007 0.38639" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="3.1716 0.4754 0.5197" quat="0.12303 1e-05 5e-05 0.9924">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.179 0.213 0.202 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.179 0.213 0.202 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="2.2918 4.1806 0.4997" quat="0.69874 0 0 0.71537">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.2347 0.8928 0.7497" quat="0.18222 1e-05 0 -0.98326">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.297 0.685 0.343 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.273 0.664 0.365 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.171 0.516 0.847 1"/>
    </body>
    <body name="Cup_0" pos="4.0938 0.6143 0.5197" quat="0.10877 -1e-05 5e-05 -0.99407">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.164 0.515 0.811 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Plate_0" pos="1.378 0.5584 0.5197" quat="0.84857 1e-05 -1e-05 -0.52908">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.714 0.812 0.901 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.714 0.812 0.901 1"/>
    </body>
    <body name="Candle_0" pos="3.9434 1.7836 0.4197" quat="0.87234 4e-05 3e-05 -0.4889">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.798 0.179 0.205 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CreditCard_0" pos="0.4528 1.5528 0.7497" quat="0.56808 0 0 0.82298">
      <geom name="CreditCard_0_g0" type="box" group="1" size="0.043 0.027 0.001" pos="0 0 0.001" rgba="0.19 0.577 0.856 1"/>
    </body>
    <body name="Book_0" pos="3.614 1.51 0.4197" quat="0.22358 1e-05 0 -0.97469">
      <geom name="Book_0_g0" type="box" group="1" size="0.0761 0.1279 0.0198" pos="0 0 0.0198" rgba="0.877 0.232 0.182 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1229 0.0168" pos="0.0766 0 0.0198" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="KeyChain_0" pos="3.5886 0.4713 0.5197" quat="0.18837 -2e-05 2e-05 -0.9821">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="CellPhone_0" pos="3.5994 1.8078 0.4197" quat="0.08 0 0 0.99679">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.944 0.897 0.95 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Box_0" pos="3.6833 0.6415 0.5197" quat="0.98729 0 0 -0.15894">
      <geom name="Box_0_g0" type="box" group="1" size="0.1069 0.0995 0.1044" pos="0 0 0.1044" rgba="0.72 0.52 0.395 1"/>
    </body>
    <body name="WateringCan_0" pos="2.873 3.974 0.4997" quat="0.8935 -2e-05 1e-05 0.44907">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.774 0.281 0.189 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.774 0.281 0.189 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.774 0.281 0.189 1"/>
    </body>
    <body name="Statue_0" pos="0.5059 1.2195 0.7497" quat="0.08026 0 0 -0.99677">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.849 0.817 0.759 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.849 0.817 0.759 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.849 0.817 0.759 1"/>
    </body>
  </worldbody>
</mujoco>
