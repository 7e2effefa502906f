id: syn-2469
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.21622493321963132, volume: 0.12837786692907424,
  height: 0.68927488282327}
- {id: 1, label: LEG_B, length: 0.29532990018863986, volume: 0.2532737869956854, height: 0.4072748956469886}
- {id: 2, label: BODY_ARM, length: 0.08796724150924365, volume: 0.18590568465672544,
  height: 0.6544159544159545}
- {id: 3, label: HEAD_UPARM, length: 0.12191374517798091, volume: 0.20490500340625237,
  height: 0.8779914529914531}
- {id: 4, label: LEG_A, length: 0.2785641799045043, volume: 0.2275376580122625, height: 0.27004909983633385}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
