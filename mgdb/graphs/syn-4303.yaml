id: syn-4303
topology: ARM*2+BODY+BODY_UPARM+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 120
nodes:
- {id: 0, label: LEG_A, length: 0.25788674819753066, volume: 0.24987354577642892,
  height: 0.30029815146094213}
- {id: 1, label: ARM_A, length: 0.15139823416634077, volume: 0.09648457258472432,
  height: 0.7119999999999999}
- {id: 2, label: BODY, length: 0.029300932495054593, volume: 0.06752655538694992,
  height: 0.6441025641025641}
- {id: 3, label: BODY_UPARM, length: 0.0668222648218555, volume: 0.1283510369246333,
  height: 0.7461538461538461}
- {id: 4, label: HEAD, length: 0.08469068950976799, volume: 0.1417551846231664, height: 0.9076923076923076}
- {id: 5, label: LEG_B, length: 0.2535038999511628, volume: 0.22862923621648962, height: 0.2791890280262373}
- {id: 6, label: ARM_B, length: 0.12702810034555898, volume: 0.084597875569044, height: 0.5853846153846155}
- {id: 7, label: UNLABELED, length: 0.029369130512728627, volume: 0.0027819929185634797,
  height: 0.43384615384615377}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [6, 7]
