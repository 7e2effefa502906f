id: syn-0811
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.14839051334330877, volume: 0.10267167145065136,
  height: 0.7638888888888888}
- {id: 1, label: LEG_B, length: 0.2499477279032549, volume: 0.24089202914550673, height: 0.2669753086419752}
- {id: 2, label: BODY, length: 0.07715910816002888, volume: 0.17984102450872155, height: 0.6666666666666669}
- {id: 3, label: HEAD, length: 0.08339904662575716, volume: 0.12166041068668579, height: 0.8949652777777777}
- {id: 4, label: ARM_A, length: 0.20587271062495818, volume: 0.1564362994038419, height: 0.73046875}
- {id: 5, label: LEG_A, length: 0.23523089334269212, volume: 0.19849856480459263,
  height: 0.2711805555555556}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
