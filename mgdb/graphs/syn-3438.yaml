id: syn-3438
topology: ARM*2+BODY+HEAD+LEG*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.01099637527501653, volume: 0.0001805488685604237,
  height: 0.8076923076923075}
- {id: 1, label: UNLABELED, length: 0.028480470224396152, volume: 0.00042128069330765527,
  height: 0.8205128205128205}
- {id: 2, label: ARM_B, length: 0.13612154513106955, volume: 0.09502888781896968,
  height: 0.8393817204301077}
- {id: 3, label: LEG_B, length: 0.18096458770245052, volume: 0.23609773712084736,
  height: 0.28300094966761635}
- {id: 4, label: BODY, length: 0.08485903828882166, volume: 0.03713288396726048, height: 0.7448280885780884}
- {id: 5, label: LOWBODY, length: 0.059669877219628534, volume: 0.1517814155031295,
  height: 0.6679131054131053}
- {id: 6, label: HEAD, length: 0.12389318358804471, volume: 0.14498074145402023, height: 0.9309863523573202}
- {id: 7, label: LEG_A, length: 0.19941653194008996, volume: 0.24079200770341844,
  height: 0.26001340707223053}
- {id: 8, label: ARM_A, length: 0.1361215451310695, volume: 0.09298266730861819, height: 0.8393817204301074}
- {id: 9, label: UNLABELED, length: 0.028480470224396162, volume: 0.00042128069330765527,
  height: 0.8205128205128205}
- {id: 10, label: UNLABELED, length: 0.01099637527501653, volume: 0.0001805488685604237,
  height: 0.8076923076923075}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
