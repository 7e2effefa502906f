id: syn-3591
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19393920701956333, volume: 0.10998690632067612,
  height: 0.9033055298115539}
- {id: 1, label: LEG_B, length: 0.24632813779028406, volume: 0.24645875491012978,
  height: 0.2676365840721376}
- {id: 2, label: BODY, length: 0.0732632642974717, volume: 0.15938578740626116, height: 0.6742263170328372}
- {id: 3, label: UNLABELED, length: 0.011096484817230023, volume: 0.0036900369003690045,
  height: 0.783132530120482}
- {id: 4, label: HEAD_UPARM, length: 0.08419176192831285, volume: 0.14635162480657066,
  height: 0.8975903614457832}
- {id: 5, label: LEG_A, length: 0.24115334236884367, volume: 0.23372217593143677,
  height: 0.2621254247760272}
- {id: 6, label: ARM_A, length: 0.15002780177829433, volume: 0.10040471372455662,
  height: 0.6755593803786575}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
