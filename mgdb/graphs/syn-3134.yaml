id: syn-3134
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11336755528820829, volume: 0.0915235145029569, height: 0.6249084249084248}
- {id: 1, label: LEG_B, length: 0.25834593290965224, volume: 0.2591523514502957, height: 0.2451770451770452}
- {id: 2, label: LOWBODY, length: 0.061246857782376485, volume: 0.11186989580399888,
  height: 0.576068376068376}
- {id: 3, label: BODY, length: 0.023987001079423427, volume: 0.02766826246127851,
  height: 0.6923076923076922}
- {id: 4, label: HEAD_UPARM, length: 0.10130837927003061, volume: 0.15678682061391155,
  height: 0.8615384615384615}
- {id: 5, label: LEG_A, length: 0.2717931811413977, volume: 0.26541819205857503, height: 0.2441724941724941}
- {id: 6, label: ARM_A, length: 0.16995109252891122, volume: 0.08758096310898339,
  height: 0.6866096866096866}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
