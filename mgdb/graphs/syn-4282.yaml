id: syn-4282
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_B, length: 0.15028927379721732, volume: 0.10322164948453609,
  height: 0.795687134502924}
- {id: 1, label: LEG_B, length: 0.22671995262107333, volume: 0.15077319587628868,
  height: 0.23649584487534628}
- {id: 2, label: BODY_LEGS, length: 0.14570399748795176, volume: 0.3461340206185567,
  height: 0.6315789473684209}
- {id: 3, label: LEG_A, length: 0.22011869375290558, volume: 0.1556701030927835, height: 0.22604588394062078}
- {id: 4, label: HEAD_UPARM, length: 0.0841036781867628, volume: 0.15115979381443298,
  height: 0.9138471177944861}
- {id: 5, label: UNLABELED, length: 0.016227248537867486, volume: 0.00902061855670103,
  height: 0.8040935672514621}
- {id: 6, label: ARM_A, length: 0.1269297037452855, volume: 0.08247422680412372, height: 0.711842105263158}
- {id: 7, label: UNLABELED, length: 0.02990745187093613, volume: 0.0015463917525773195,
  height: 0.5921052631578946}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
- [6, 7]
