id: syn-0649
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.2275816188952663, volume: 0.2316471314003701, height: 0.2476190476190477}
- {id: 1, label: ARM_B, length: 0.10578057274828416, volume: 0.0919185687847008, height: 0.6441885964912282}
- {id: 2, label: BODY, length: 0.0873731675703854, volume: 0.13571869216533003, height: 0.5809716599190282}
- {id: 3, label: LEG_A, length: 0.25255656601198245, volume: 0.28881348961546366,
  height: 0.2690058479532164}
- {id: 4, label: HEAD_UPARM, length: 0.1005996054493966, volume: 0.15134690520254987,
  height: 0.8667763157894739}
- {id: 5, label: ARM_A, length: 0.22610846932468504, volume: 0.10055521283158543,
  height: 0.6554276315789473}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
