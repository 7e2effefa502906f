id: syn-1011
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.20851343959741903, volume: 0.0978173719376392, height: 0.6217948717948717}
- {id: 1, label: BODY_LEGS, length: 0.40841945301267973, volume: 0.6680623608017817,
  height: 0.32758620689655177}
- {id: 2, label: UNLABELED, length: 0.019215330290277378, volume: 0.0064142538975501115,
  height: 0.6785714285714285}
- {id: 3, label: HEAD, length: 0.10545691683511749, volume: 0.12017817371937638, height: 0.7678571428571429}
- {id: 4, label: ARM_A, length: 0.25839486026450637, volume: 0.10752783964365255,
  height: 0.8497023809523809}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
