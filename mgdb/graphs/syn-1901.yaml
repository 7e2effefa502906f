id: syn-1901
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18089535999304757, volume: 0.10486713020287647,
  height: 0.8299120234604105}
- {id: 1, label: LEG_B, length: 0.2673188898203818, volume: 0.24249928564625203, height: 0.2191328175370728}
- {id: 2, label: BODY, length: 0.08263368823145942, volume: 0.1961139156110106, height: 0.5684046345811052}
- {id: 3, label: HEAD, length: 0.07733209967807707, volume: 0.11629679017049244, height: 0.7663352272727272}
- {id: 4, label: ARM_A, length: 0.17442201939125787, volume: 0.10620059053243165,
  height: 0.6273510971786835}
- {id: 5, label: LEG_A, length: 0.2173979428857762, volume: 0.23402228783693685, height: 0.250097125097125}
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
