id: syn-3404
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17660810332181406, volume: 0.11193984962406016,
  height: 0.7070833333333333}
- {id: 1, label: LEG_B, length: 0.24293739160078845, volume: 0.24697744360902257,
  height: 0.2565925925925926}
- {id: 2, label: BODY, length: 0.0760544689734947, volume: 0.1685413533834587, height: 0.6274509803921569}
- {id: 3, label: HEAD, length: 0.089710201255637, volume: 0.12318796992481204, height: 0.8792982456140349}
- {id: 4, label: LEG_A, length: 0.23521168259007133, volume: 0.2389774436090226, height: 0.27611111111111114}
- {id: 5, label: ARM_A, length: 0.17947815225819444, volume: 0.11037593984962407,
  height: 0.7074999999999999}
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
