id: syn-1201
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_r+reach_side_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_r
  left_arm_pose: reach_side_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.16739348842676668, volume: 0.09783664459161147,
  height: 0.566728452270621}
- {id: 1, label: HEAD, length: 0.08325286953379606, volume: 0.11620309050772624, height: 0.7582329317269078}
- {id: 2, label: BODY, length: 0.08625874519096377, volume: 0.19947019867549667, height: 0.5609939759036144}
- {id: 3, label: ARM_A, length: 0.20616848814345812, volume: 0.12671081677704193,
  height: 0.8362863217576186}
- {id: 4, label: LEG_B, length: 0.23061973658337268, volume: 0.23408388520971302,
  height: 0.22432587492828446}
- {id: 5, label: LEG_A, length: 0.22630667212164265, volume: 0.22569536423841058,
  height: 0.23493975903614459}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
