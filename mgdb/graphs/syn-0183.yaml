id: syn-0183
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.28661199165062023, volume: 0.2453296279141578, height: 0.40288022479803315}
- {id: 1, label: HEAD_UPARM, length: 0.09953209433865993, volume: 0.1642735834491277,
  height: 0.8972602739726028}
- {id: 2, label: LEG_A, length: 0.3065955388139721, volume: 0.2402346765477845, height: 0.26891006551518754}
- {id: 3, label: BODY_ARM, length: 0.11578459890534869, volume: 0.24903504708970203,
  height: 0.684931506849315}
- {id: 4, label: ARM_A, length: 0.191475776291399, volume: 0.10112706499922804, height: 0.8390410958904111}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
