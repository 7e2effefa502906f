id: syn-2388
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18495007205386804, volume: 0.10739169948500454,
  height: 0.8385185185185186}
- {id: 1, label: BODY, length: 0.0737352967120394, volume: 0.14525901242047864, height: 0.5835978835978837}
- {id: 2, label: HEAD, length: 0.09791238022987846, volume: 0.1442744622841563, height: 0.7716049382716049}
- {id: 3, label: LEG_A, length: 0.25796985043603077, volume: 0.2727961223871554, height: 0.24474678760393048}
- {id: 4, label: ARM_A, length: 0.16506311543149493, volume: 0.12806725234777339,
  height: 0.5897119341563786}
- {id: 5, label: LEG_A, length: 0.08061211009093437, volume: 0.12087246289003332,
  height: 0.4891534391534391}
- {id: 6, label: LEG_B, length: 0.139757175045754, volume: 0.08133898818539835, height: 0.3564444444444444}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
