id: syn-0954
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17068910594886022, volume: 0.10027315181954358,
  height: 0.8508928571428573}
- {id: 1, label: LEG_B, length: 0.2210598527239603, volume: 0.22301524363380032, height: 0.2785714285714286}
- {id: 2, label: BODY, length: 0.07128011502800707, volume: 0.1950832672482157, height: 0.6580952380952382}
- {id: 3, label: HEAD, length: 0.1442970391920249, volume: 0.14503480482861927, height: 0.9255102040816326}
- {id: 4, label: LEG_A, length: 0.2252729207071548, volume: 0.23446999735659532, height: 0.26564625850340134}
- {id: 5, label: ARM_A, length: 0.16740096639999266, volume: 0.10212353511322583,
  height: 0.8508928571428571}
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
