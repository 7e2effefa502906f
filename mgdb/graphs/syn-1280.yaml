id: syn-1280
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_A, length: 0.1959126760407895, volume: 0.12049861495844875, height: 0.7534566050308179}
- {id: 1, label: LEG_B, length: 0.2486124830827643, volume: 0.22108725761772852, height: 0.28260869565217395}
- {id: 2, label: BODY, length: 0.08486967520689168, volume: 0.2058518005540166, height: 0.6745169082125604}
- {id: 3, label: HEAD_UPARM, length: 0.21725450294995494, volume: 0.22299168975069256,
  height: 0.9454236845541193}
- {id: 4, label: LEG_A, length: 0.25335066271959955, volume: 0.22957063711911357,
  height: 0.26949620427881293}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
