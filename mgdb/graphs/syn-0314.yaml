id: syn-0314
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17329001608954955, volume: 0.10144697090157417,
  height: 0.7812206572769954}
- {id: 1, label: LEG_B, length: 0.2516656741389835, volume: 0.2742884401335665, height: 0.27648499693815054}
- {id: 2, label: BODY, length: 0.069056211449009, volume: 0.17300047702337415, height: 0.677139761646804}
- {id: 3, label: HEAD, length: 0.08569919542052847, volume: 0.11639370329146127, height: 0.8934859154929576}
- {id: 4, label: LEG_A, length: 0.22871604139324406, volume: 0.24057878836062965,
  height: 0.4610999329309189}
- {id: 5, label: ARM_A, length: 0.19157286150868547, volume: 0.09429162028939418,
  height: 0.8397887323943661}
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
