id: syn-2034
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19416430616888855, volume: 0.10575368521160247,
  height: 0.8297898338220919}
- {id: 1, label: LEG_B, length: 0.2886810596934964, volume: 0.24355682358535424, height: 0.2191328175370728}
- {id: 2, label: BODY, length: 0.02283445261023867, volume: 0.02615311459819306, height: 0.6429924242424242}
- {id: 3, label: LOWBODY, length: 0.07879936177259983, volume: 0.15786970993818356,
  height: 0.5454545454545453}
- {id: 4, label: HEAD_UPARM, length: 0.09417371550022931, volume: 0.16795054683785068,
  height: 0.7611408199643493}
- {id: 5, label: LEG_A, length: 0.2351817571921056, volume: 0.22786495482643843, height: 0.250097125097125}
- {id: 6, label: ARM_A, length: 0.08616534706244154, volume: 0.07085116500237755,
  height: 0.6050505050505053}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
