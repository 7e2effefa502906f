id: syn-2534
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.16298463466230428, volume: 0.12987976844292712,
  height: 0.7078787878787881}
- {id: 1, label: LEG_B, length: 0.23944392380383672, volume: 0.23482262134481224,
  height: 0.2808641975308642}
- {id: 2, label: BODY, length: 0.08488384349066365, volume: 0.18346445005195192, height: 0.6433080808080809}
- {id: 3, label: HEAD_UPARM, length: 0.2610869037880581, volume: 0.2263618821433873,
  height: 0.9342286501377413}
- {id: 4, label: LEG_A, length: 0.25160069425513726, volume: 0.2254712780169215, height: 0.2680463168268046}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
