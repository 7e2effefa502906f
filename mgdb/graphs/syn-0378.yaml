id: syn-0378
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1836640266349895, volume: 0.09876932786367941, height: 0.8504464285714286}
- {id: 1, label: LEG_B, length: 0.2539650581848926, volume: 0.27011675607447144, height: 0.23365251897860584}
- {id: 2, label: BODY, length: 0.07621636433676952, volume: 0.17450299779110132, height: 0.59510582010582}
- {id: 3, label: HEAD, length: 0.07565064396552815, volume: 0.10997159987377722, height: 0.784920634920635}
- {id: 4, label: ARM_A, length: 0.1912701092202044, volume: 0.14673398548437994, height: 0.6370327700972862}
- {id: 5, label: LEG_A, length: 0.21923379765761578, volume: 0.19990533291259072,
  height: 0.3829861111111111}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
