id: syn-3124
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l+a_pose+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
  left_arm_pose: a_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.19203840816810125, volume: 0.1059755441052065, height: 0.8487634749524414}
- {id: 1, label: LEG_B, length: 0.2529324589321287, volume: 0.2666307775128816, height: 0.2739848282016956}
- {id: 2, label: BODY, length: 0.07229293493631543, volume: 0.15842497885103438, height: 0.6867469879518072}
- {id: 3, label: UNLABELED, length: 0.012369017333162079, volume: 0.004691225101899562,
  height: 0.7951807228915664}
- {id: 4, label: LEG_A, length: 0.21898273478445035, volume: 0.24025224948088902,
  height: 0.46830801466736516}
- {id: 5, label: HEAD, length: 0.07592864651611846, volume: 0.12035684072906251, height: 0.9036144578313253}
- {id: 6, label: ARM_A, length: 0.17545579932972377, volume: 0.10366838421902638,
  height: 0.7507530120481927}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
