id: syn-3746
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02480875714322147, volume: 0.0013946155711860296,
  height: 0.9197530864197532}
- {id: 1, label: UNLABELED, length: 0.02480875714322147, volume: 0.0019403347077370846,
  height: 0.9362139917695474}
- {id: 2, label: ARM_A, length: 0.18097689951567136, volume: 0.11429784137763764,
  height: 0.8902202856451221}
- {id: 3, label: LEG_B, length: 0.2569758881389157, volume: 0.2697065243754547, height: 0.27928141817030705}
- {id: 4, label: BODY, length: 0.07012849746673218, volume: 0.15213436817851078, height: 0.691358024691358}
- {id: 5, label: HEAD_UPARM, length: 0.231954799450087, volume: 0.2307785593014795,
  height: 0.9387288523090993}
- {id: 6, label: LEG_A, length: 0.2103464011421508, volume: 0.22974775648799417, height: 0.4686458945718205}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
