id: syn-0695
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.21687298795860266, volume: 0.17549084491506725,
  height: 0.685049019607843}
- {id: 1, label: LEG_B, length: 0.2301575246546413, volume: 0.20858151334656957, height: 0.25084459459459457}
- {id: 2, label: LOWBODY, length: 0.07247713259200574, volume: 0.16390911096404145,
  height: 0.6324404761904762}
- {id: 3, label: BODY, length: 0.016504371031822375, volume: 0.01014780498566071,
  height: 0.7638888888888887}
- {id: 4, label: HEAD, length: 0.08087755186036263, volume: 0.11692036179130817, height: 0.8906249999999999}
- {id: 5, label: LEG_A, length: 0.23947298178050588, volume: 0.2320758879329362, height: 0.2572408536585365}
- {id: 6, label: ARM_A, length: 0.14363745012205925, volume: 0.0928744760644165, height: 0.6781249999999999}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
