id: syn-2780
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.118092790994819, volume: 0.0983357012380759, height: 0.5246835443037974}
- {id: 1, label: LEG_B, length: 0.25650167494766174, volume: 0.2655774304850822, height: 0.19895432030820032}
- {id: 2, label: BODY, length: 0.07455381851157335, volume: 0.14369799066368985, height: 0.48813291139240506}
- {id: 3, label: HEAD_UPARM, length: 0.08694316272503412, volume: 0.14542317840470875,
  height: 0.7081161578555472}
- {id: 4, label: LEG_A, length: 0.2666581067008432, volume: 0.25218185508422974, height: 0.1981287837094111}
- {id: 5, label: ARM_A, length: 0.1972504461200686, volume: 0.09478384412421352, height: 0.7922561429635144}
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
