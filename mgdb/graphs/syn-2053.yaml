id: syn-2053
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.20301739556175097, volume: 0.10502283105022832,
  height: 0.7916666666666667}
- {id: 1, label: LEG_B, length: 0.23085789909120544, volume: 0.2628310502283105, height: 0.2263271162123386}
- {id: 2, label: BODY, length: 0.0686659287727921, volume: 0.1612785388127854, height: 0.5303921568627451}
- {id: 3, label: HEAD_UPARM, length: 0.2704111314611393, volume: 0.22009132420091324,
  height: 0.7906758448060076}
- {id: 4, label: LEG_A, length: 0.2270476451131123, volume: 0.2507762557077626, height: 0.2212885154061625}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
