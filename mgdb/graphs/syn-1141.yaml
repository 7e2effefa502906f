id: syn-1141
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r+walk_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
  left_arm_pose: walk_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.08100986101562162, volume: 0.021842766750455062,
  height: 0.9377777777777777}
- {id: 1, label: ARM_B, length: 0.08639276518023464, volume: 0.0888445869810176, height: 0.8408888888888887}
- {id: 2, label: LOWARM_A, length: 0.08120166230341676, volume: 0.04377221114674527,
  height: 0.9766666666666666}
- {id: 3, label: LEG_B, length: 0.20321163483085003, volume: 0.2288289850047673, height: 0.40493827160493834}
- {id: 4, label: HEAD, length: 0.07743114671101417, volume: 0.08485741527260121, height: 0.8791111111111113}
- {id: 5, label: BODY, length: 0.06937953005328255, volume: 0.17534887752448647, height: 0.6669629629629629}
- {id: 6, label: LEG_A, length: 0.2225070768191593, volume: 0.24954494235936556, height: 0.26824691358024677}
- {id: 7, label: ARM_A, length: 0.1384206149196104, volume: 0.10314639854381558, height: 0.6949333333333333}
- {id: 8, label: UNLABELED, length: 0.018815620488966112, volume: 0.0006934211666811131,
  height: 0.5266666666666667}
- {id: 9, label: UNLABELED, length: 0.021630087677844294, volume: 0.003120395250065009,
  height: 0.52}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
