id: syn-1172
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+rest
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.030168535153400112, volume: 0.002861486184387016,
  height: 0.5808823529411765}
- {id: 1, label: ARM_B, length: 0.1437475988940935, volume: 0.0870964857372798, height: 0.7571301247771836}
- {id: 2, label: UNLABELED, length: 0.022108283793854128, volume: 0.000715371546096754,
  height: 0.6066176470588236}
- {id: 3, label: LEG_B, length: 0.2369651463908288, volume: 0.24206384691048916, height: 0.28112175102599174}
- {id: 4, label: BODY, length: 0.018218409241361852, volume: 0.019046767414826075,
  height: 0.7810457516339869}
- {id: 5, label: HEAD, length: 0.07982369526362325, volume: 0.12858803541089153, height: 0.90406162464986}
- {id: 6, label: LOWBODY, length: 0.06572593714087793, volume: 0.163194133953322,
  height: 0.6699346405228759}
- {id: 7, label: LEG_A, length: 0.2391644176455845, volume: 0.24939640525798087, height: 0.29411764705882354}
- {id: 8, label: ARM_A, length: 0.1640779764763761, volume: 0.1070374675847268, height: 0.8542934415145369}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 7]
- [6, 8]
