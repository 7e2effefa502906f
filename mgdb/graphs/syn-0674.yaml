id: syn-0674
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18314976650230375, volume: 0.0990673339399454, height: 0.8374999999999999}
- {id: 1, label: BODY, length: 0.01628930379457894, volume: 0.01137397634212921, height: 0.711111111111111}
- {id: 2, label: HEAD, length: 0.08216515568164155, volume: 0.12613739763421292, height: 0.81875}
- {id: 3, label: LEG_B, length: 0.22814962657566829, volume: 0.24897634212920838,
  height: 0.41406249999999994}
- {id: 4, label: LOWBODY, length: 0.06545925120307601, volume: 0.14331210191082805,
  height: 0.6131410256410256}
- {id: 5, label: LEG_A, length: 0.2638559342725312, volume: 0.2631938125568699, height: 0.24635416666666674}
- {id: 6, label: ARM_A, length: 0.16093096197020018, volume: 0.1079390354868062, height: 0.7701149425287357}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
