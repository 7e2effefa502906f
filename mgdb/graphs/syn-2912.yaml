id: syn-2912
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.16964669087743306, volume: 0.09376006873590377,
  height: 0.8540069686411148}
- {id: 1, label: LEG_B, length: 0.22959912875995578, volume: 0.2486306519170873, height: 0.4585711814564952}
- {id: 2, label: BODY, length: 0.06959387989841884, volume: 0.18139834604231553, height: 0.6892784552845529}
- {id: 3, label: HEAD, length: 0.0797472790763309, volume: 0.1123402427236602, height: 0.9017216642754663}
- {id: 4, label: ARM_A, length: 0.1918768937294585, volume: 0.14112340242723662, height: 0.7401761517615176}
- {id: 5, label: LOWBODY, length: 0.015010650344077808, volume: 0.010095585866179788,
  height: 0.5745257452574526}
- {id: 6, label: LEG_A, length: 0.24452547731432514, volume: 0.21265170228761682,
  height: 0.2584887613582018}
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
