id: syn-1215
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.03379895167135454, volume: 0.0007104795737122558,
  height: 0.5943661971830987}
- {id: 1, label: ARM_A, length: 0.19911135970099073, volume: 0.10541740674955595,
  height: 0.7410617551462622}
- {id: 2, label: LEG_B, length: 0.28175126021037883, volume: 0.2418294849023091, height: 0.28169014084507044}
- {id: 3, label: BODY_ARM, length: 0.09733277936823197, volume: 0.23561278863232685,
  height: 0.6690140845070423}
- {id: 4, label: HEAD_UPARM, length: 0.10151453292962301, volume: 0.18428063943161638,
  height: 0.8873239436619719}
- {id: 5, label: LEG_A, length: 0.28649111611942096, volume: 0.2321492007104796, height: 0.2689158205044218}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
