id: syn-0177
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.19449756033504753, volume: 0.09903606965174129,
  height: 0.7442922374429224}
- {id: 1, label: LEG_B, length: 0.2869603486509708, volume: 0.24300373134328357, height: 0.40288022479803315}
- {id: 2, label: BODY_ARM, length: 0.11139363688602268, volume: 0.25342039800995025,
  height: 0.684931506849315}
- {id: 3, label: HEAD_UPARM, length: 0.1001802696978456, volume: 0.16246890547263682,
  height: 0.8972602739726028}
- {id: 4, label: LEG_A, length: 0.30696818443011337, volume: 0.24207089552238806,
  height: 0.26891006551518754}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
