id: syn-0530
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1871943235705763, volume: 0.1040942232192933, height: 0.6121442125237191}
- {id: 1, label: LEG_B, length: 0.23606329255677347, volume: 0.22310712282669654,
  height: 0.23529411764705885}
- {id: 2, label: BODY, length: 0.08049058907613288, volume: 0.2087492989343802, height: 0.5595588235294118}
- {id: 3, label: HEAD, length: 0.0831087850266816, volume: 0.12181716208637126, height: 0.7580882352941176}
- {id: 4, label: LEG_A, length: 0.24318424658468027, volume: 0.23791362871564775,
  height: 0.2261437908496731}
- {id: 5, label: ARM_A, length: 0.16995876318515543, volume: 0.10431856421761075,
  height: 0.8294117647058823}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
