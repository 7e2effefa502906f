id: syn-2837
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17399712177867888, volume: 0.09039731514561006,
  height: 0.6959821428571428}
- {id: 1, label: BODY, length: 0.016458902507646464, volume: 0.012233409115513696,
  height: 0.8071428571428572}
- {id: 2, label: HEAD, length: 0.06101490909698445, volume: 0.10490418967197143, height: 0.9142857142857144}
- {id: 3, label: LOWBODY, length: 0.08789218434361667, volume: 0.21208184475479053,
  height: 0.6714285714285715}
- {id: 4, label: LEG_B, length: 0.2371731601196423, volume: 0.2453177438562304, height: 0.2739682539682539}
- {id: 5, label: LEG_A, length: 0.22459648605617835, volume: 0.24575078488686805,
  height: 0.293154761904762}
- {id: 6, label: ARM_A, length: 0.17445599680217255, volume: 0.08769080870412473,
  height: 0.8527777777777776}
- {id: 7, label: UNLABELED, length: 0.024411239295080406, volume: 0.0016239038648911987,
  height: 0.8514285714285714}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [6, 7]
