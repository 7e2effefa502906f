id: syn-3508
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_A, length: 0.24909215382570196, volume: 0.1259734855240473, height: 0.8143382352941176}
- {id: 1, label: BODY_LEGS, length: 0.4105090657810108, volume: 0.6551334641222282,
  height: 0.3768115942028986}
- {id: 2, label: HEAD_UPARM, length: 0.283115488318674, volume: 0.21431543903454014,
  height: 0.9466463414634148}
- {id: 3, label: UNLABELED, length: 0.027019405497562547, volume: 0.0008917424647761726,
  height: 0.9687500000000001}
- {id: 4, label: UNLABELED, length: 0.03026388657705065, volume: 0.0036858688544081806,
  height: 0.9925000000000002}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
