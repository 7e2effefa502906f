id: syn-2746
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.14220922461808183, volume: 0.09189079054604726,
  height: 0.6538461538461537}
- {id: 1, label: LEG_B, length: 0.2332798195844403, volume: 0.2526487367563162, height: 0.24541440217391297}
- {id: 2, label: BODY, length: 0.013028043406955596, volume: 0.016809290953545233,
  height: 0.7326388888888888}
- {id: 3, label: HEAD, length: 0.07423646775781018, volume: 0.10971882640586798, height: 0.8749999999999999}
- {id: 4, label: LOWBODY, length: 0.05284229795723663, volume: 0.05093724531377344,
  height: 0.5149147727272727}
- {id: 5, label: LOWBODY, length: 0.059652686659387846, volume: 0.1317237163814181,
  height: 0.601748511904762}
- {id: 6, label: LEG_A, length: 0.2390602294486845, volume: 0.24093317033414832, height: 0.24541440217391297}
- {id: 7, label: ARM_A, length: 0.1856912305674031, volume: 0.10533822330888346, height: 0.8087606837606837}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
