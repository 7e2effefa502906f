id: syn-2307
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.038699640524841344, volume: 0.00365742151782993,
  height: 0.7047619047619048}
- {id: 1, label: UNLABELED, length: 0.024715156330183674, volume: 0.0012191405059433099,
  height: 0.7066666666666667}
- {id: 2, label: ARM_A, length: 0.16867379536897387, volume: 0.11269430051813471,
  height: 0.819111111111111}
- {id: 3, label: LEG_B, length: 0.24726729435599137, volume: 0.2517525144772935, height: 0.28750000000000003}
- {id: 4, label: BODY, length: 0.07955949488059617, volume: 0.1662602864980189, height: 0.7000000000000001}
- {id: 5, label: HEAD_UPARM, length: 0.22201127455194128, volume: 0.23087473331301434,
  height: 0.95015873015873}
- {id: 6, label: LEG_A, length: 0.21907334398747239, volume: 0.23354160316976533,
  height: 0.48699999999999993}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
