id: syn-4569
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_A, length: 0.12159163746917388, volume: 0.093671760338427, height: 0.6883861236802412}
- {id: 1, label: LOWBODY, length: 0.06768988928519495, volume: 0.03815937149270482,
  height: 0.6223776223776224}
- {id: 2, label: LEG_A, length: 0.1948123508009955, volume: 0.14970214970214968, height: 0.22256410256410256}
- {id: 3, label: BODY_LEGS, length: 0.115076857728976, volume: 0.2608132608132608,
  height: 0.5615384615384615}
- {id: 4, label: LOWBODY, length: 0.03583960710487963, volume: 0.03755503755503755,
  height: 0.725128205128205}
- {id: 5, label: BODY, length: 0.03664320702003707, volume: 0.03608736942070275, height: 0.7854700854700855}
- {id: 6, label: LEG_B, length: 0.16498145209330295, volume: 0.12941379608046275,
  height: 0.2461538461538461}
- {id: 7, label: HEAD_UPARM, length: 0.08309911366520151, volume: 0.16204782871449538,
  height: 0.9072978303747534}
- {id: 8, label: ARM_B, length: 0.18026588483223846, volume: 0.09254942588275922,
  height: 0.63767258382643}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [5, 7]
- [5, 8]
- [7, 8]
