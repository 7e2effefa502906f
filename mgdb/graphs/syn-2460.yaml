id: syn-2460
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18596321978002425, volume: 0.09643186711780989,
  height: 0.7028985507246376}
- {id: 1, label: BODY, length: 0.07893685298685824, volume: 0.18978775761304215, height: 0.5437198067632849}
- {id: 2, label: HEAD, length: 0.08237673121737588, volume: 0.1251922485389111, height: 0.727621483375959}
- {id: 3, label: ARM_A, length: 0.17284153301692873, volume: 0.11404183328206705,
  height: 0.8043478260869563}
- {id: 4, label: LEG_B, length: 0.22166377623849143, volume: 0.22669947708397414,
  height: 0.22834512976070093}
- {id: 5, label: LEG_A, length: 0.22810905680344135, volume: 0.24607812980621346,
  height: 0.2207061362935553}
- {id: 6, label: UNLABELED, length: 0.03010882995688022, volume: 0.0017686865579821592,
  height: 0.9891304347826086}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 6]
- [4, 5]
