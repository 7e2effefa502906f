id: syn-3732
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1936674685631573, volume: 0.10867469879518071, height: 0.8897786675564453}
- {id: 1, label: LEG_B, length: 0.2162345284891214, volume: 0.23963855421686744, height: 0.27858293075684387}
- {id: 2, label: LOWBODY, length: 0.06568597985506631, volume: 0.1507831325301205,
  height: 0.6486625514403292}
- {id: 3, label: BODY, length: 0.016363625854437295, volume: 0.02506024096385542,
  height: 0.76440329218107}
- {id: 4, label: UNLABELED, length: 0.010763984974603786, volume: 0.007228915662650602,
  height: 0.5432098765432098}
- {id: 5, label: HEAD, length: 0.08826057146756268, volume: 0.12433734939759035, height: 0.888888888888889}
- {id: 6, label: LEG_A, length: 0.22218886354392006, volume: 0.1964457831325301, height: 0.23834719072814312}
- {id: 7, label: ARM_A, length: 0.1868349772521311, volume: 0.14783132530120482, height: 0.7104056437389772}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 7]
- [6, 7]
