id: syn-3041
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16954611763367122, volume: 0.10254474061768483,
  height: 0.6266276041666667}
- {id: 1, label: LEG_B, length: 0.23516569298233408, volume: 0.23204711923280227,
  height: 0.22946217494089832}
- {id: 2, label: BODY, length: 0.08249661064120142, volume: 0.20418334214301895, height: 0.5673225308641975}
- {id: 3, label: UNLABELED, length: 0.010876394860698585, volume: 0.0037755795514611496,
  height: 0.6666666666666667}
- {id: 4, label: HEAD, length: 0.07708368781824818, volume: 0.11538171109265273, height: 0.7604166666666666}
- {id: 5, label: LEG_A, length: 0.24468226675820448, volume: 0.24314732311409804,
  height: 0.22548611111111108}
- {id: 6, label: ARM_A, length: 0.1801492293056421, volume: 0.09892018424828211, height: 0.8385416666666665}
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
