id: syn-2055
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.1556448266165279, volume: 0.08981472773441174, height: 0.6557120500782474}
- {id: 1, label: BODY, length: 0.014523757808094388, volume: 0.017210570864290415,
  height: 0.7449139280125195}
- {id: 2, label: HEAD_UPARM, length: 0.26680575581403776, volume: 0.228439763001975,
  height: 0.8806313055638797}
- {id: 3, label: LEG_B, length: 0.25035842771961175, volume: 0.25298598702153674,
  height: 0.2489380728817348}
- {id: 4, label: LOWBODY, length: 0.07282324330030304, volume: 0.18423775039969903,
  height: 0.619718309859155}
- {id: 5, label: LEG_A, length: 0.23984398874142526, volume: 0.22731120097808707,
  height: 0.2657053431701319}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
