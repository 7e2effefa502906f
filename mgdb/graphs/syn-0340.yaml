id: syn-0340
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.20989797234590962, volume: 0.09452201933404941,
  height: 0.6815068493150684}
- {id: 1, label: LEG_B, length: 0.28306645837995215, volume: 0.25118919748350466,
  height: 0.4032314717246225}
- {id: 2, label: BODY_ARM, length: 0.1059319374802337, volume: 0.2646923431026546,
  height: 0.684931506849315}
- {id: 3, label: HEAD_UPARM, length: 0.09830083269484441, volume: 0.15682062298603652,
  height: 0.8972602739726028}
- {id: 4, label: LEG_A, length: 0.3028027990990601, volume: 0.2327758170937548, height: 0.26891006551518754}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
