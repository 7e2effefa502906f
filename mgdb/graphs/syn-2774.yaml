id: syn-2774
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_r+arms_raised+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_r
  left_arm_pose: arms_raised
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.021336620458635044, volume: 0.0009670140754270978,
  height: 0.5266323024054982}
- {id: 1, label: ARM_B, length: 0.1623597688901764, volume: 0.10132158590308368, height: 0.6408934707903781}
- {id: 2, label: LEG_B, length: 0.24934706282071653, volume: 0.26399484259159767,
  height: 0.23519693365054184}
- {id: 3, label: BODY, length: 0.06890837631110426, volume: 0.1675083270656495, height: 0.5775486827033219}
- {id: 4, label: HEAD, length: 0.07720790963396311, volume: 0.11668636510153646, height: 0.7519708914493632}
- {id: 5, label: ARM_A, length: 0.17748682899322252, volume: 0.10003223380251423,
  height: 0.8256259204712811}
- {id: 6, label: LEG_A, length: 0.24335343289218211, volume: 0.2494896314601912, height: 0.24749281155761274}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
