id: syn-3205
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1497734860168752, volume: 0.09343891402714932, height: 0.663888888888889}
- {id: 1, label: HEAD, length: 0.08332432494301711, volume: 0.13536953242835595, height: 0.8995098039215685}
- {id: 2, label: LEG_B, length: 0.2099468042816586, volume: 0.23861236802413271, height: 0.424375}
- {id: 3, label: BODY, length: 0.019455261102969627, volume: 0.017873303167420813,
  height: 0.7697916666666667}
- {id: 4, label: LOWBODY, length: 0.058604827871953286, volume: 0.12187028657616893,
  height: 0.6812499999999999}
- {id: 5, label: LEG_A, length: 0.25470918584972435, volume: 0.276998491704374, height: 0.28402777777777766}
- {id: 6, label: ARM_A, length: 0.1929235874129557, volume: 0.11508295625942684, height: 0.8532051282051281}
- {id: 7, label: UNLABELED, length: 0.015008265747523541, volume: 0.00030165912518853697,
  height: 0.859375}
- {id: 8, label: UNLABELED, length: 0.01625425677332248, volume: 0.0004524886877828054,
  height: 0.8499999999999999}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
