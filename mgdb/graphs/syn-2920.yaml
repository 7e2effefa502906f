id: syn-2920
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18244064366774282, volume: 0.10118349504211537,
  height: 0.7891986062717771}
- {id: 1, label: LEG_B, length: 0.22616598577010275, volume: 0.24725450474464228,
  height: 0.4588306521363084}
- {id: 2, label: BODY, length: 0.06855325861121997, volume: 0.17923019511675017, height: 0.6892784552845529}
- {id: 3, label: HEAD, length: 0.07817696569664254, volume: 0.11024629491416996, height: 0.9017216642754663}
- {id: 4, label: ARM_A, length: 0.18900780264806008, volume: 0.1409531933041902, height: 0.7401761517615176}
- {id: 5, label: LOWBODY, length: 0.014786199540278015, volume: 0.010022390446742723,
  height: 0.5745257452574526}
- {id: 6, label: LEG_A, length: 0.24086914406595386, volume: 0.2111099264313893, height: 0.2584887613582018}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
