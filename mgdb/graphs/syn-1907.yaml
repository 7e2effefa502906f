id: syn-1907
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17674974868909188, volume: 0.1050071530758226, height: 0.8299120234604105}
- {id: 1, label: LEG_B, length: 0.2611926950332803, volume: 0.24282308059132096, height: 0.2191328175370728}
- {id: 2, label: BODY, length: 0.08073995722568318, volume: 0.19685264663805438, height: 0.5684046345811052}
- {id: 3, label: HEAD, length: 0.07555986612495338, volume: 0.11645207439198857, height: 0.7663352272727272}
- {id: 4, label: ARM_A, length: 0.17010157161878522, volume: 0.10433953266571293,
  height: 0.6333874458874458}
- {id: 5, label: LEG_A, length: 0.2124157953640342, volume: 0.23385789222699097, height: 0.250097125097125}
- {id: 6, label: UNLABELED, length: 0.02324036594417183, volume: 0.0006676204101096804,
  height: 0.5236742424242423}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
