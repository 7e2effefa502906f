id: syn-0399
topology: BODY+BODY_LEGS+HEAD_UPARM+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together+head_on_shoulder_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_A, length: 0.269130561726315, volume: 0.1810989643268124, height: 0.7500721500721502}
- {id: 1, label: BODY, length: 0.13080524031580343, volume: 0.24884925201380895, height: 0.6933333333333334}
- {id: 2, label: BODY_LEGS, length: 0.3008325393083505, volume: 0.37960299194476405,
  height: 0.2532467532467532}
- {id: 3, label: HEAD_UPARM, length: 0.29923165864953116, volume: 0.1904487917146145,
  height: 0.9603174603174603}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
