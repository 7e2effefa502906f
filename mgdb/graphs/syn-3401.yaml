id: syn-3401
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16609848986120124, volume: 0.11292270531400968,
  height: 0.7526658357568203}
- {id: 1, label: LEG_B, length: 0.2477216577988366, volume: 0.24299516908212562, height: 0.3981507425049033}
- {id: 2, label: LOWBODY, length: 0.07841502134516902, volume: 0.17258454106280194,
  height: 0.6631230805575242}
- {id: 3, label: BODY, length: 0.01717251941324192, volume: 0.015277777777777777,
  height: 0.783132530120482}
- {id: 4, label: LEG_A, length: 0.2548201233921303, volume: 0.2433574879227053, height: 0.2664776754075124}
- {id: 5, label: HEAD, length: 0.08653135851457433, volume: 0.12010869565217391, height: 0.9031419796834397}
- {id: 6, label: ARM_A, length: 0.14924082967484656, volume: 0.0927536231884058, height: 0.7564102564102564}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
