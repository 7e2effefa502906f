id: syn-2765
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15916452307152235, volume: 0.10389085396664982,
  height: 0.6568287037037037}
- {id: 1, label: LEG_B, length: 0.24393248735815581, volume: 0.2590197069226882, height: 0.2452445652173912}
- {id: 2, label: BODY, length: 0.07001524710102829, volume: 0.18191005558362808, height: 0.6025390625}
- {id: 3, label: HEAD, length: 0.07860464964299614, volume: 0.107933299646286, height: 0.874080882352941}
- {id: 4, label: LEG_A, length: 0.24657723283500063, volume: 0.2523496715512885, height: 0.24524456521739127}
- {id: 5, label: ARM_A, length: 0.17893672530866844, volume: 0.09368367862556846,
  height: 0.6956597222222223}
- {id: 6, label: UNLABELED, length: 0.022769134682628277, volume: 0.001212733703890854,
  height: 0.5325520833333333}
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
- [5, 6]
