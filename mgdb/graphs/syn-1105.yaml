id: syn-1105
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.23317915219259996, volume: 0.10968824516470901,
  height: 0.6698039215686274}
- {id: 1, label: BODY_LEGS, length: 0.3760273042586999, volume: 0.6642232623862935,
  height: 0.32393509127789044}
- {id: 2, label: HEAD, length: 0.1232442467506685, volume: 0.12161088050869912, height: 0.7698529411764705}
- {id: 3, label: ARM_A, length: 0.2675492967980317, volume: 0.10447761194029852, height: 0.8400735294117646}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
