id: syn-2839
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.16122550799718335, volume: 0.0936675461741425, height: 0.7987500000000003}
- {id: 1, label: LEG_B, length: 0.25120222328256675, volume: 0.260773966578716, height: 0.28356481481481477}
- {id: 2, label: BODY, length: 0.07942043052042541, volume: 0.19173262972735272, height: 0.7007352941176471}
- {id: 3, label: HEAD, length: 0.07633349523155838, volume: 0.11477572559366757, height: 0.9116666666666667}
- {id: 4, label: LEG_A, length: 0.25120222328256664, volume: 0.2502198768689534, height: 0.28356481481481477}
- {id: 5, label: ARM_A, length: 0.18061611968569966, volume: 0.088830255057168, height: 0.8600694444444443}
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
