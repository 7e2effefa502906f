id: syn-0829
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.2116599465894717, volume: 0.11389354568315171, height: 0.7930453431372547}
- {id: 1, label: LEG_B, length: 0.23711200279268105, volume: 0.2532481139983236, height: 0.22497106481481483}
- {id: 2, label: BODY, length: 0.0709303090671218, volume: 0.16125314333612742, height: 0.5312499999999999}
- {id: 3, label: HEAD_UPARM, length: 0.24295762166209794, volume: 0.21626152556580053,
  height: 0.8023504273504272}
- {id: 4, label: LEG_A, length: 0.23734011988862755, volume: 0.25534367141659686,
  height: 0.22987049549549554}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
