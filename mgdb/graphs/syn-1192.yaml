id: syn-1192
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17014596242275112, volume: 0.10720209515495414,
  height: 0.6407960199004974}
- {id: 1, label: UNLABELED, length: 0.01562276052768841, volume: 0.004277608031427324,
  height: 0.7761194029850746}
- {id: 2, label: HEAD, length: 0.07061088609175023, volume: 0.12378873854212133, height: 0.8955223880597014}
- {id: 3, label: LEG_B, length: 0.25780973649940947, volume: 0.24906154517677867,
  height: 0.2672005824535857}
- {id: 4, label: BODY, length: 0.0821583919149587, volume: 0.2023570493234395, height: 0.6492537313432836}
- {id: 5, label: ARM_A, length: 0.16321921046007465, volume: 0.09410737669140112,
  height: 0.862907683803206}
- {id: 6, label: LEG_A, length: 0.2404330520833673, volume: 0.21920558707987772, height: 0.28139788860575166}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
