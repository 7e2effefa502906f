id: syn-2823
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16902510412618826, volume: 0.09496387812794473,
  height: 0.7119428090832631}
- {id: 1, label: LEG_B, length: 0.23969032398474105, volume: 0.25013087634802644,
  height: 0.41047671840354766}
- {id: 2, label: BODY, length: 0.08063471732994518, volume: 0.19422050047115488, height: 0.6897018970189702}
- {id: 3, label: HEAD, length: 0.07882040037750634, volume: 0.10888912155795205, height: 0.9077743902439025}
- {id: 4, label: LEG_A, length: 0.26789464603495755, volume: 0.2537954140927652, height: 0.27059364933271973}
- {id: 5, label: ARM_A, length: 0.16393480814666178, volume: 0.09800020940215685,
  height: 0.7845528455284553}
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
