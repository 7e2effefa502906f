id: syn-2810
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17411556182706492, volume: 0.1, height: 0.8342803030303031}
- {id: 1, label: LEG_B, length: 0.27410896290119, volume: 0.27999999999999997, height: 0.23636831275720163}
- {id: 2, label: BODY, length: 0.06790870605623615, volume: 0.1598941798941799, height: 0.5939814814814814}
- {id: 3, label: HEAD, length: 0.0823346426903783, volume: 0.11417989417989417, height: 0.7702205882352942}
- {id: 4, label: LEG_A, length: 0.2277115547842647, volume: 0.24455026455026457, height: 0.3891975308641974}
- {id: 5, label: ARM_A, length: 0.17382057174086585, volume: 0.10137566137566138,
  height: 0.6104166666666666}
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
