id: syn-2067
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2286344273841761, volume: 0.2308124824290132, height: 0.3997465948685461}
- {id: 1, label: ARM_B, length: 0.16264541169555266, volume: 0.10448880142442132,
  height: 0.6859925788497215}
- {id: 2, label: BODY, length: 0.07550543670982085, volume: 0.15312529284977977, height: 0.6826298701298701}
- {id: 3, label: LOWBODY, length: 0.017407356422032564, volume: 0.020897760284884263,
  height: 0.5714285714285714}
- {id: 4, label: HEAD, length: 0.07477599303411975, volume: 0.12220035610533221, height: 0.9017857142857142}
- {id: 5, label: ARM_A, length: 0.19939429954333407, volume: 0.16024739949395558,
  height: 0.7298701298701299}
- {id: 6, label: LEG_A, length: 0.24163707521096403, volume: 0.20822790741261363,
  height: 0.2509939040551285}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
