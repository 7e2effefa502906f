id: syn-0632
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15581516218471933, volume: 0.1034021193530396, height: 0.7644927536231884}
- {id: 1, label: LEG_B, length: 0.24272993102456994, volume: 0.22197434467373117,
  height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.08276371528571283, volume: 0.2078081427774679, height: 0.6605902777777778}
- {id: 3, label: HEAD, length: 0.08545585143107587, volume: 0.12158393753485777, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.2500519871617275, volume: 0.2369213608477412, height: 0.26697530864197516}
- {id: 5, label: ARM_A, length: 0.18318335291219462, volume: 0.10831009481316228,
  height: 0.8468013468013468}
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
