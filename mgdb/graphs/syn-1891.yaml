id: syn-1891
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18195369861433908, volume: 0.10459813794413833,
  height: 0.8299120234604105}
- {id: 1, label: LEG_B, length: 0.26888285423223046, volume: 0.24187725631768955,
  height: 0.2191328175370728}
- {id: 2, label: BODY, length: 0.08311714133760031, volume: 0.19561086832604982, height: 0.5684046345811052}
- {id: 3, label: HEAD, length: 0.07778453553800192, volume: 0.11618848565456964, height: 0.7663352272727272}
- {id: 4, label: ARM_A, length: 0.16959192832756428, volume: 0.10887326619798594,
  height: 0.7185828877005348}
- {id: 5, label: LEG_A, length: 0.218669841950264, volume: 0.23285198555956682, height: 0.250097125097125}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
