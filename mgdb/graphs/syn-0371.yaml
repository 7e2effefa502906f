id: syn-0371
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.18382591885800925, volume: 0.09900373599003735,
  height: 0.7791095890410958}
- {id: 1, label: BODY, length: 0.09106610723048662, volume: 0.21793275217932753, height: 0.6446414182111201}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.25168974741618055, volume: 0.21948941469489416,
  height: 0.8900996264009963}
- {id: 3, label: LEG_B, length: 0.24522343155730136, volume: 0.25093399750934, height: 0.25610482430017856}
- {id: 4, label: LEG_A, length: 0.22819479493802217, volume: 0.212640099626401, height: 0.2671232876712329}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
