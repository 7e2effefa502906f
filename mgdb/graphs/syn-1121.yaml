id: syn-1121
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l+arm_raised_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
  left_arm_pose: arm_raised_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.14862228022037913, volume: 0.11051454138702461,
  height: 0.7099911582670204}
- {id: 1, label: LOWBODY, length: 0.07145720136420762, volume: 0.14675615212527965,
  height: 0.5689655172413793}
- {id: 2, label: BODY, length: 0.030439513992382716, volume: 0.027919463087248325,
  height: 0.6674329501915709}
- {id: 3, label: LEG_B, length: 0.26965393063947346, volume: 0.2767785234899329, height: 0.24211298606016135}
- {id: 4, label: HEAD, length: 0.08462397930268885, volume: 0.12787472035794184, height: 0.7753147235905855}
- {id: 5, label: LEG_A, length: 0.21880086429849982, volume: 0.22174496644295305,
  height: 0.383847549909256}
- {id: 6, label: ARM_A, length: 0.17640223018236856, volume: 0.08841163310961969,
  height: 0.8449644225506294}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
