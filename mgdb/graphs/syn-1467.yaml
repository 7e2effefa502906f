id: syn-1467
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.028954925892697637, volume: 0.0015535991714137752,
  height: 0.5666666666666665}
- {id: 1, label: ARM_B, length: 0.18056739763236795, volume: 0.09451061626100465,
  height: 0.7338638373121134}
- {id: 2, label: LEG_B, length: 0.27673929592970464, volume: 0.278612118073537, height: 0.26651873767258377}
- {id: 3, label: BODY, length: 0.019522413287721974, volume: 0.019549456240290006,
  height: 0.7756410256410255}
- {id: 4, label: HEAD_UPARM, length: 0.08887158428959076, volume: 0.13775245986535475,
  height: 0.8974358974358974}
- {id: 5, label: LOWBODY, length: 0.07125516515748455, volume: 0.13710512687726567,
  height: 0.6730769230769231}
- {id: 6, label: LEG_A, length: 0.22511964628074896, volume: 0.24067840497151735,
  height: 0.4677843523997369}
- {id: 7, label: ARM_A, length: 0.10896957152968359, volume: 0.09023821853961678,
  height: 0.7070512820512822}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
