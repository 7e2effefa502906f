id: syn-1144
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17886352383422982, volume: 0.09981005007770678,
  height: 0.8484848484848484}
- {id: 1, label: LEG_B, length: 0.2586072378654883, volume: 0.2453807632533241, height: 0.2567004169148302}
- {id: 2, label: BODY, length: 0.09028457098831431, volume: 0.1927991711276118, height: 0.6720386784850927}
- {id: 3, label: HEAD, length: 0.08493602745703455, volume: 0.12838887929545847, height: 0.9092465753424657}
- {id: 4, label: LEG_A, length: 0.2552714189389686, volume: 0.2215506820929028, height: 0.2567004169148302}
- {id: 5, label: ARM_A, length: 0.13203722091596432, volume: 0.11207045415299602,
  height: 0.7116438356164386}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
