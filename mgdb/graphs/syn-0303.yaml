id: syn-0303
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.18532647043591094, volume: 0.13389453621346886,
  height: 0.6815384615384618}
- {id: 1, label: LEG_B, length: 0.2284572296214653, volume: 0.1999682337992376, height: 0.23461538461538461}
- {id: 2, label: UNLABELED, length: 0.016604946501878957, volume: 0.009847522236340535,
  height: 0.49401709401709404}
- {id: 3, label: LOWBODY, length: 0.07652470517528012, volume: 0.19567979669631513,
  height: 0.6307692307692306}
- {id: 4, label: BODY, length: 0.015577741781269302, volume: 0.013500635324015249,
  height: 0.7675213675213673}
- {id: 5, label: HEAD, length: 0.07475054151577847, volume: 0.10546378653113087, height: 0.892307692307692}
- {id: 6, label: LEG_A, length: 0.24395165871040203, volume: 0.2485705209656925, height: 0.2576312576312575}
- {id: 7, label: ARM_A, length: 0.15880670625801488, volume: 0.09307496823379924,
  height: 0.78921308576481}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
