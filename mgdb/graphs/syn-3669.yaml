id: syn-3669
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.019354901320453356, volume: 0.0010391833241640688,
  height: 0.7458333333333332}
- {id: 1, label: ARM_B, length: 0.17858482411541093, volume: 0.10526315789473684,
  height: 0.7022569444444444}
- {id: 2, label: UNLABELED, length: 0.01403609879144788, volume: 0.0006724127391649857,
  height: 0.7578125}
- {id: 3, label: BODY, length: 0.07180796881820403, volume: 0.17562198178372762, height: 0.5464409722222223}
- {id: 4, label: UNLABELED, length: 0.013346103424646103, volume: 0.006907512684149399,
  height: 0.6377314814814815}
- {id: 5, label: HEAD, length: 0.08049057125106351, volume: 0.12402958616052327, height: 0.7393790849673203}
- {id: 6, label: LEG_B, length: 0.20989004176005033, volume: 0.23613912830857633,
  height: 0.2299382716049383}
- {id: 7, label: ARM_A, length: 0.17880739099141785, volume: 0.10471300201723822,
  height: 0.8280228758169934}
- {id: 8, label: LEG_A, length: 0.2336820995273061, volume: 0.2456140350877193, height: 0.2112608932461873}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 8]
