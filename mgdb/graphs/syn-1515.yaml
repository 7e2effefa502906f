id: syn-1515
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: LEG_B, length: 0.2269787265041642, volume: 0.2376526818906001, height: 0.3943376068376068}
- {id: 1, label: ARM_B, length: 0.16356129819640863, volume: 0.09904407859798195,
  height: 0.7010073260073261}
- {id: 2, label: BODY, length: 0.07915606185437572, volume: 0.2056558682952735, height: 0.6797385620915033}
- {id: 3, label: LEG_A, length: 0.2496798014428775, volume: 0.2547796070100903, height: 0.25393162393162394}
- {id: 4, label: HEAD, length: 0.07989199005972761, volume: 0.10647902283590015, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.17358808796539285, volume: 0.09519383961763143,
  height: 0.733863837312113}
- {id: 6, label: UNLABELED, length: 0.027144033977053495, volume: 0.0011949017525225705,
  height: 0.5666666666666665}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
