id: syn-1886
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.19404376772701445, volume: 0.12020484171322159,
  height: 0.8086873638344227}
- {id: 1, label: LEG_B, length: 0.22843473798169248, volume: 0.23091247672253257,
  height: 0.30567426400759723}
- {id: 2, label: BODY, length: 0.08436522099855778, volume: 0.19906890130353813, height: 0.6944444444444444}
- {id: 3, label: HEAD_UPARM, length: 0.21169394960798585, volume: 0.2153631284916201,
  height: 0.9552875243664716}
- {id: 4, label: LEG_A, length: 0.2814623236847495, volume: 0.23445065176908747, height: 0.2678289992119779}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
