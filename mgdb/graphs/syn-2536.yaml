id: syn-2536
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.21327537522329224, volume: 0.12507649938800489,
  height: 0.9059459459459459}
- {id: 1, label: LEG_B, length: 0.255634106589317, volume: 0.25260097919216645, height: 0.28750000000000003}
- {id: 2, label: BODY, length: 0.07194620139124491, volume: 0.1461903304773562, height: 0.6933333333333335}
- {id: 3, label: HEAD_UPARM, length: 0.23265816255714428, volume: 0.2381425948592411,
  height: 0.9463565891472867}
- {id: 4, label: LEG_A, length: 0.22648615423900142, volume: 0.23798959608323134,
  height: 0.48699999999999993}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
