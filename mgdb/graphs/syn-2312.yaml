id: syn-2312
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1923164650744223, volume: 0.1150022593764121, height: 0.8463317911434236}
- {id: 1, label: LEG_B, length: 0.24106220324929062, volume: 0.24009640006025004,
  height: 0.22830504422663153}
- {id: 2, label: HEAD, length: 0.0851745790098983, volume: 0.12336195210122006, height: 0.7633840052875082}
- {id: 3, label: BODY, length: 0.07617808412220023, volume: 0.18037355023346888, height: 0.5681179775280899}
- {id: 4, label: LEG_A, length: 0.238910120116236, volume: 0.23602952251845155, height: 0.24157303370786515}
- {id: 5, label: ARM_A, length: 0.16635854842795272, volume: 0.10513631571019731,
  height: 0.7217448777263714}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
