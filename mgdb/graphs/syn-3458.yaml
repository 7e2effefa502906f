id: syn-3458
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020288503547127062, volume: 0.0018997426155166071,
  height: 0.4852430555555555}
- {id: 1, label: UNLABELED, length: 0.024729479937054988, volume: 0.0023899987743596024,
  height: 0.47986111111111107}
- {id: 2, label: ARM_B, length: 0.16473050759704944, volume: 0.11557788944723615,
  height: 0.6310185185185186}
- {id: 3, label: HEAD, length: 0.09640520194100508, volume: 0.1281407035175879, height: 0.7598684210526315}
- {id: 4, label: LEG_B, length: 0.19807447265229122, volume: 0.22698860154430686,
  height: 0.3954199735449735}
- {id: 5, label: BODY, length: 0.07016413114000085, volume: 0.14536095109694813, height: 0.5783730158730158}
- {id: 6, label: ARM_A, length: 0.18701213934107325, volume: 0.10718225272704987,
  height: 0.8469328703703702}
- {id: 7, label: LEG_A, length: 0.2385955638443981, volume: 0.2724598602769947, height: 0.24043501048218027}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
