id: syn-1612
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_r+reach_side_l+rest
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_r
  left_arm_pose: reach_side_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.17565982487362525, volume: 0.10941303759805247,
  height: 0.5988372093023256}
- {id: 1, label: BODY, length: 0.09804911513509285, volume: 0.22815796591831217, height: 0.5755813953488371}
- {id: 2, label: UNLABELED, length: 0.013456963667969432, volume: 0.008249932377603462,
  height: 0.686046511627907}
- {id: 3, label: HEAD, length: 0.08772322373640756, volume: 0.109277792804977, height: 0.7848837209302325}
- {id: 4, label: ARM_A, length: 0.14935694710563205, volume: 0.08155261022450636,
  height: 0.8488372093023255}
- {id: 5, label: LEG_B, length: 0.25087641869348265, volume: 0.25006762239653774,
  height: 0.2296511627906977}
- {id: 6, label: LEG_A, length: 0.22487750678779017, volume: 0.21328103868001083,
  height: 0.23769605191995669}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
