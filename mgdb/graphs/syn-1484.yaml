id: syn-1484
topology: ARM_C+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_C, length: 0.4088301311164981, volume: 0.19933961110431703, height: 0.801142005958292}
- {id: 1, label: LOWBODY, length: 0.057322971164152546, volume: 0.03509844686315275,
  height: 0.6934697855750487}
- {id: 2, label: BODY, length: 0.03779507505443994, volume: 0.019811666870490404,
  height: 0.8627819548872182}
- {id: 3, label: BODY_LEGS, length: 0.356543667855351, volume: 0.6005870123517183,
  height: 0.3247126436781609}
- {id: 4, label: LOWBODY, length: 0.0449652552539574, volume: 0.04720557661734133,
  height: 0.75062656641604}
- {id: 5, label: UNLABELED, length: 0.024487710040716492, volume: 0.007582242876360525,
  height: 0.832236842105263}
- {id: 6, label: HEAD, length: 0.07005518951488439, volume: 0.0903754433166198, height: 0.9276315789473684}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [5, 6]
