id: syn-1649
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r+hand_on_belly_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.19614453526041098, volume: 0.09660367384696708,
  height: 0.7005494505494506}
- {id: 1, label: LEG_B, length: 0.2828642724606293, volume: 0.24686137174573805, height: 0.3983739837398374}
- {id: 2, label: BODY_ARM, length: 0.10589418920262247, volume: 0.2506938020351526,
  height: 0.6730769230769232}
- {id: 3, label: HEAD_UPARM, length: 0.10810913373672142, volume: 0.16294436368441917,
  height: 0.8910256410256411}
- {id: 4, label: LEG_A, length: 0.3069878693396158, volume: 0.242896788687723, height: 0.25384615384615383}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
