id: syn-3415
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.15856883058840396, volume: 0.1112674333251774, height: 0.6375791695988738}
- {id: 1, label: LEG_B, length: 0.25895548751188385, volume: 0.27220455101541474,
  height: 0.23083464154892722}
- {id: 2, label: BODY, length: 0.07189030485156406, volume: 0.14974308783949108, height: 0.5716553287981859}
- {id: 3, label: HEAD, length: 0.09638341362916222, volume: 0.128823097626621, height: 0.7545649838882922}
- {id: 4, label: ARM_A, length: 0.20223517054739001, volume: 0.10979936383655495,
  height: 0.8353557639271925}
- {id: 5, label: LEG_A, length: 0.2119667928715959, volume: 0.2281624663567409, height: 0.3875931324910916}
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
