<mujoco model="living_room_train_17">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.62 0.55 0.45 1"/>
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="vase" file="vase.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.725 1.65 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="4.025 3.85 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="3.025 2.9 0.05" material="floor" pos="2.875 2.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="3.025 2.9 0.05" material="wall" pos="2.875 2.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.735 0.05 1.25" material="wall" pos="5.8 0.635 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="5.8 1.82 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="5.78 1.82 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="5.735 2.15 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="1.665 0.05 1.25" material="wall" pos="5.8 3.935 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.975 0.05 1.25" material="wall" pos="2.875 5.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.85 0.05 1.25" material="wall" pos="-0.05 2.75 1.25" euler="0 0 -1.5708"/>
    <body name="Sofa_0" pos="1.4887 5.06 0" quat="0 0 0 -1">
      <geom name="Sofa_0_g0" type="box" group="1" size="1.023 0.43 0.2" pos="0 0 0.2" rgba="0.239 0.329 0.454 1"/>
      <geom name="Sofa_0_g1" type="box" group="1" size="0.923 0.33 0.06" pos="0 0.08 0.46" rgba="0.291 0.401 0.554 1"/>
      <geom name="Sofa_0_g2" type="box" group="1" size="1.023 0.09 0.2" pos="0 -0.34 0.6" rgba="0.239 0.329 0.454 1"/>
      <geom name="Sofa_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.973 0 0.52" rgba="0.239 0.329 0.454 1"/>
      <geom name="Sofa_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.973 0 0.52" rgba="0.239 0.329 0.454 1"/>
    </body>
    <body name="CoffeeTable_0" pos="1.4887 3.873 0" quat="0 0 0 -1">
      <geom name="CoffeeTable_0_g0" type="box" group="1" size="0.46 0.307 0.025" pos="0 0 0.395" rgba="0.644 0.48 0.351 1"/>
      <geom name="CoffeeTable_0_g1" type="box" group="1" size="0.025 0.025 0.185" pos="-0.4 -0.247 0.185" rgba="0.644 0.48 0.351 1"/>
      <geom name="CoffeeTable_0_g2" type="box" group="1" size="0.025 0.025 0.185" pos="-0.4 0.247 0.185" rgba="0.644 0.48 0.351 1"/>
      <geom name="CoffeeTable_0_g3" type="box" group="1" size="0.025 0.025 0.185" pos="0.4 -0.247 0.185" rgba="0.644 0.48 0.351 1"/>
      <geom name="CoffeeTable_0_g4" type="box" group="1" size="0.025 0.025 0.185" pos="0.4 0.247 0.185" rgba="0.644 0.48 0.351 1"/>
    </body>
    <body name="TVStand_0" pos="3.4308 0.23 0" quat="1 0 0 0">
      <geom name="TVStand_0_g0" type="box" group="1" size="0.60053 0.22 0.25" pos="0 0 0.25" rgba="0.449 0.256 0.154 1"/>
      <geom name="TVStand_0_g1" type="box" group="1" size="0.57053 0.006 0.105" pos="0 0.223 0.125" rgba="0.577 0.391 0.251 1"/>
      <geom name="TVStand_0_g2" type="box" group="1" size="0.57053 0.006 0.105" pos="0 0.223 0.375" rgba="0.577 0.391 0.251 1"/>
    </body>
    <body name="ArmChair_0" pos="2.1961 0.44 0" quat="1 0 0 0">
      <geom name="ArmChair_0_g0" type="box" group="1" size="0.4631 0.43 0.2" pos="0 0 0.2" rgba="0.342 0.443 0.311 1"/>
      <geom name="ArmChair_0_g1" type="box" group="1" size="0.3631 0.33 0.06" pos="0 0.08 0.46" rgba="0.417 0.54 0.38 1"/>
      <geom name="ArmChair_0_g2" type="box" group="1" size="0.4631 0.09 0.2" pos="0 -0.34 0.6" rgba="0.342 0.443 0.311 1"/>
      <geom name="ArmChair_0_g3" type="box" group="1" size="0.05 0.43 0.12" pos="-0.4131 0 0.52" rgba="0.342 0.443 0.311 1"/>
      <geom name="ArmChair_0_g4" type="box" group="1" size="0.05 0.43 0.12" pos="0.4131 0 0.52" rgba="0.342 0.443 0.311 1"/>
    </body>
    <body name="ShelvingUnit_0" pos="5.56 4.8519 0" quat="0.70711 0 0 0.70711">
      <geom name="ShelvingUnit_0_g0" type="box" group="1" size="0.015 0.18 0.9" pos="-0.46773 0 0.9" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g1" type="box" group="1" size="0.015 0.18 0.9" pos="0.46773 0 0.9" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g2" type="box" group="1" size="0.48273 0.01 0.9" pos="0 -0.17 0.9" rgba="0.654 0.544 0.416 1"/>
      <geom name="ShelvingUnit_0_g3" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 0.04" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g4" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 0.5" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g5" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 0.95" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g6" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 1.4" rgba="0.817 0.68 0.52 1"/>
      <geom name="ShelvingUnit_0_g7" type="box" group="1" size="0.45273 0.17 0.015" pos="0 0.01 1.78" rgba="0.817 0.68 0.52 1"/>
    </body>
    <body name="SideTable_0" pos="4.3229 0.235 0" quat="1 0 0 0">
      <geom name="SideTable_0_g0" type="box" group="1" size="0.257 0.225 0.025" pos="0 0 0.539" rgba="0.446 0.299 0.168 1"/>
      <geom name="SideTable_0_g1" type="box" group="1" size="0.015 0.205 0.257" pos="-0.227 0 0.257" rgba="0.446 0.299 0.168 1"/>
      <geom name="SideTable_0_g2" type="box" group="1" size="0.015 0.205 0.257" pos="0.227 0 0.257" rgba="0.446 0.299 0.168 1"/>
      <geom name="SideTable_0_g3" type="box" group="1" size="0.207 0.01 0.06" pos="0 0.195 0.454" rgba="0.517 0.362 0.256 1"/>
    </body>
    <body name="Desk_0" pos="0.31 2.4489 0" quat="0.70711 0 0 -0.70711">
      <geom name="Desk_0_g0" type="box" group="1" size="0.542 0.3 0.025" pos="0 0 0.725" rgba="0.761 0.677 0.482 1"/>
      <geom name="Desk_0_g1" type="box" group="1" size="0.015 0.28 0.35" pos="-0.512 0 0.35" rgba="0.761 0.677 0.482 1"/>
      <geom name="Desk_0_g2" type="box" group="1" size="0.015 0.28 0.35" pos="0.512 0 0.35" rgba="0.761 0.677 0.482 1"/>
      <geom name="Desk_0_g3" type="box" group="1" size="0.492 0.01 0.06" pos="0 0.27 0.64" rgba="0.387 0.253 0.157 1"/>
    </body>
    <body name="Ottoman_0" pos="1.8983 2.6087 0" quat="-0.70711 0 0 0.70711">
      <geom name="Ottoman_0_g0" type="box" group="1" size="0.3 0.3 0.18" pos="0 0 0.18" rgba="0.261 0.371 0.486 1"/>
      <geom name="Ottoman_0_g1" type="box" group="1" size="0.29 0.29 0.04" pos="0 0 0.4" rgba="0.307 0.436 0.572 1"/>
    </body>
    <body name="Painting_0" pos="0 4.5162 1.4662" quat="0.70711 0 0 -0.70711">
      <geom name="Painting_0_g0" type="box" group="1" size="0.41612 0.015 0.26431" pos="0 0.015 0.26431" rgba="0.412 0.315 0.193 1"/>
      <geom name="Painting_0_g1" type="box" group="1" size="0.36612 0.003 0.21431" pos="0 0.032 0.26431" rgba="0.624 0.288 0.345 1"/>
      <geom name="Painting_0_g2" type="box" group="1" size="0.16476 0.003 0.08573" pos="-0.10984 0.036 0.31718" rgba="0.92 0.743 0.172 1"/>
      <geom name="Painting_0_g3" type="ellipsoid" group="1" size="0.10984 0.003 0.07501" pos="0.12814 0.036 0.21145" rgba="0.98 0.746 0.178 1"/>
    </body>
    <body name="Painting_1" pos="2.9866 0 1.3448" quat="1 0 0 0">
      <geom name="Painting_1_g0" type="box" group="1" size="0.34423 0.015 0.26024" pos="0 0.015 0.26024" rgba="0.529 0.392 0.255 1"/>
      <geom name="Painting_1_g1" type="box" group="1" size="0.29423 0.003 0.21024" pos="0 0.032 0.26024" rgba="0.546 0.368 0.348 1"/>
      <geom name="Painting_1_g2" type="box" group="1" size="0.1324 0.003 0.0841" pos="-0.08827 0.036 0.31229" rgba="0.961 0.723 0.228 1"/>
      <geom name="Painting_1_g3" type="ellipsoid" group="1" size="0.08827 0.003 0.07359" pos="0.10298 0.036 0.2082" rgba="0.562 0.294 0.73 1"/>
    </body>
    <body name="Painting_2" pos="1.665 5.5 1.4727" quat="0 0 0 -1">
      <geom name="Painting_2_g0" type="box" group="1" size="0.49799 0.015 0.3427" pos="0 0.015 0.3427" rgba="0.759 0.676 0.492 1"/>
      <geom name="Painting_2_g1" type="box" group="1" size="0.44799 0.003 0.2927" pos="0 0.032 0.3427" rgba="0.706 0.691 0.639 1"/>
      <geom name="Painting_2_g2" type="box" group="1" size="0.20159 0.003 0.11708" pos="-0.1344 0.036 0.41124" rgba="0.608 0.326 0.694 1"/>
      <geom name="Painting_2_g3" type="ellipsoid" group="1" size="0.1344 0.003 0.10245" pos="0.1568 0.036 0.27416" rgba="0.294 0.686 0.353 1"/>
    </body>
    <body name="Window_0" pos="0 2.625 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.545 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.495 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.585 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="5.75 2.47 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Television_0" pos="3.5149 0.2809 0.4997" quat="0.99999 2e-05 0 -0.00458">
      <geom name="Television_0_g0" type="box" group="1" size="0.15 0.1 0.01" pos="0 0 0.01" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g1" type="box" group="1" size="0.03 0.02 0.06" pos="0 -0.02 0.08" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g2" type="box" group="1" size="0.45284 0.025 0.26265" pos="0 -0.02 0.40265" rgba="0.18 0.18 0.2 1"/>
      <geom name="Television_0_g3" type="box" group="1" size="0.43284 0.004 0.24265" pos="0 0.007 0.40265" rgba="0.05 0.08 0.14 1"/>
    </body>
    <body name="Laptop_0" pos="1.2181 5.0346 0.5197" quat="0.86001 5e-05 -3e-05 -0.51028">
      <geom name="Laptop_0_g0" type="box" group="1" size="0.16 0.11 0.009" pos="0 0 0.009" rgba="0.885 0.875 0.852 1"/>
      <geom name="Laptop_0_g1" type="box" group="1" size="0.14 0.0495 0.001" pos="0 0.02 0.019" rgba="0.07 0.07 0.08 1"/>
      <geom name="Laptop_0_g2" type="box" group="1" size="0.04 0.025 0.001" pos="0 0.09 0.0185" rgba="0.18 0.18 0.2 1"/>
      <geom name="Laptop_0_g3" type="box" group="1" size="0.16 0.005 0.11" pos="0 -0.14251 0.11709" euler="-0.3 0 0" rgba="0.885 0.875 0.852 1"/>
      <geom name="Laptop_0_g4" type="box" group="1" size="0.148 0.001 0.098" pos="0 -0.13725 0.11871" euler="-0.3 0 0" rgba="0.2 0.35 0.6 1"/>
    </body>
    <body name="RemoteControl_0" pos="1.4268 3.7396 0.4197" quat="0.972 0 0 -0.23499">
      <geom name="RemoteControl_0_g0" type="box" group="1" size="0.02 0.085 0.01" pos="0 0 0.01" rgba="0.07 0.07 0.08 1"/>
      <geom name="RemoteControl_0_g1" type="box" group="1" size="0.008 0.008 0.002" pos="0 0.06 0.021" rgba="0.8 0.15 0.15 1"/>
      <geom name="RemoteControl_0_g2" type="box" group="1" size="0.013 0.035 0.002" pos="0 -0.01 0.021" rgba="0.45 0.45 0.48 1"/>
    </body>
    <body name="Vase_0" pos="0.4109 2.7211 0.7497" quat="0.99837 0 1e-05 -0.05716">
      <geom name="Vase_0_g0" type="mesh" group="1" pos="0 0 0" mesh="vase" rgba="0.945 0.749 0.17 1"/>
      <geom name="Vase_0_g1" type="sphere" group="1" size="0.035" pos="0 0 0.36" rgba="0.625 0.306 0.673 1"/>
      <geom name="Vase_0_g2" type="sphere" group="1" size="0.03" pos="0.04 0 0.34" rgba="0.607 0.327 0.677 1"/>
    </body>
    <body name="Cup_0" pos="4.1962 0.3637 0.5637" quat="0.10389 1e-05 -4e-05 0.99459">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.943 0.946 0.942 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Statue_0" pos="1.503 4.8636 0.5197" quat="0.82235 0 0 0.56898">
      <geom name="Statue_0_g0" type="box" group="1" size="0.05 0.05 0.015" pos="0 0 0.015" rgba="0.58 0.455 0.304 1"/>
      <geom name="Statue_0_g1" type="capsule" group="1" size="0.03 0.06" pos="0 0 0.1" rgba="0.58 0.455 0.304 1"/>
      <geom name="Statue_0_g2" type="sphere" group="1" size="0.035" pos="0 0 0.2" rgba="0.58 0.455 0.304 1"/>
    </body>
    <body name="Watch_0" pos="0.2749 2.5106 0.7497" quat="0.82763 0 0 -0.56128">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.457 0.296 0.161 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="0.7908 4.9964 0.5197" quat="0.50335 0 0 -0.86408">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.05 0.039 0.082 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Plate_0" pos="0.2746 2.1925 0.7497" quat="0.00145 0 0 1">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.921 0.929 0.912 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.921 0.929 0.912 1"/>
    </body>
    <body name="Newspaper_0" pos="2.2255 0.5139 0.5197" quat="0.24543 0 0 0.96941">
      <geom name="Newspaper_0_g0" type="box" group="1" size="0.1486 0.2047 0.0048" pos="0 0 0.0048" rgba="0.87 0.854 0.817 1"/>
    </body>
    <body name="Candle_0" pos="5.6271 4.9497 1.4147" quat="0.94683 -3e-05 5e-05 -0.32172">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.886 0.827 0.537 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="WateringCan_0" pos="5.548 4.8655 0.0547" quat="0.7966 1e-05 1e-05 0.60451">
      <geom name="WateringCan_0_g0" type="cylinder" group="1" size="0.08 0.09" pos="0 0 0.09" rgba="0.658 0.664 0.749 1"/>
      <geom name="WateringCan_0_g1" type="cylinder" group="1" size="0.012 0.1" pos="0.13 0 0.13" euler="0 0.9 0" rgba="0.658 0.664 0.749 1"/>
      <geom name="WateringCan_0_g2" type="box" group="1" size="0.05 0.01 0.01" pos="0 0 0.22" rgba="0.658 0.664 0.749 1"/>
    </body>
    <body name="KeyChain_0" pos="1.1308 4.0417 0.4197" quat="0.96094 -3e-05 -3e-05 0.27677">
      <geom name="KeyChain_0_g0" type="cylinder" group="1" size="0.015 0.002" pos="0 0 0.002" rgba="0.68 0.7 0.73 1"/>
      <geom name="KeyChain_0_g1" type="box" group="1" size="0.025 0.006 0.002" pos="0.035 0 0.002" rgba="0.8 0.7 0.3 1"/>
    </body>
    <body name="Book_0" pos="1.9229 4.9478 0.5197" quat="0.92186 0 0 -0.38753">
      <geom name="Book_0_g0" type="box" group="1" size="0.0825 0.1271 0.0219" pos="0 0 0.0219" rgba="0.707 0.67 0.556 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1221 0.0189" pos="0.083 0 0.0219" rgba="0.95 0.93 0.85 1"/>
    </body>
  </worldbody>
</mujoco>
