id: syn-2808
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.15602315747340334, volume: 0.09891512444160816,
  height: 0.7707231040564375}
- {id: 1, label: LEG_B, length: 0.25495343834694134, volume: 0.2532439906402893, height: 0.29629629629629634}
- {id: 2, label: BODY, length: 0.08395980412360361, volume: 0.18815145713677942, height: 0.6920842411038491}
- {id: 3, label: HEAD, length: 0.07303503093538162, volume: 0.11157200595617954, height: 0.9066358024691359}
- {id: 4, label: LEG_A, length: 0.2609801411296866, volume: 0.24441608168474793, height: 0.2815764482431149}
- {id: 5, label: ARM_A, length: 0.1710484279909835, volume: 0.10370134014039566, height: 0.7213991769547324}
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
