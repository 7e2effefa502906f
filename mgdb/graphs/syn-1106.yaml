id: syn-1106
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1666180583176912, volume: 0.10535073123741132, height: 0.8484848484848484}
- {id: 1, label: LEG_B, length: 0.24726457798796678, volume: 0.242227865837639, height: 0.2567004169148302}
- {id: 2, label: UNLABELED, length: 0.013708113338715827, volume: 0.0058674139591908215,
  height: 0.7808219178082191}
- {id: 3, label: BODY, length: 0.07076835678089394, volume: 0.18837026009282773, height: 0.6643835616438356}
- {id: 4, label: HEAD, length: 0.08372893585570683, volume: 0.12733164024870827, height: 0.903303787268332}
- {id: 5, label: LEG_A, length: 0.24407506996832196, volume: 0.23101847797530428,
  height: 0.2567004169148302}
- {id: 6, label: ARM_A, length: 0.17383688775070333, volume: 0.09983361064891845,
  height: 0.8410128684101287}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
