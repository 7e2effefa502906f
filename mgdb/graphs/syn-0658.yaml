id: syn-0658
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.20088109732798468, volume: 0.10306375309754448,
  height: 0.8750000000000003}
- {id: 1, label: LEG_B, length: 0.24968391862649564, volume: 0.24419914395134035,
  height: 0.26666666666666655}
- {id: 2, label: BODY, length: 0.09042585864574125, volume: 0.21885559810768188, height: 0.667483660130719}
- {id: 3, label: HEAD, length: 0.07764410585047271, volume: 0.11635503491777426, height: 0.901851851851852}
- {id: 4, label: LEG_A, length: 0.24003672149562744, volume: 0.21941878801531875,
  height: 0.2777777777777778}
- {id: 5, label: ARM_A, length: 0.1413282980536781, volume: 0.09810768191034015, height: 0.7664141414141412}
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
