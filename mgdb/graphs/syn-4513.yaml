id: syn-4513
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 555
nodes:
- {id: 0, label: LEG_B, length: 0.23732217823546953, volume: 0.13377750504076444,
  height: 0.18308270676691732}
- {id: 1, label: LEG_A, length: 0.15266225722137158, volume: 0.11650740773209434,
  height: 0.2571428571428572}
- {id: 2, label: BODY_LEGS, length: 0.15414924884644637, volume: 0.3907249934250899,
  height: 0.6}
- {id: 3, label: UNLABELED, length: 0.020651760288499826, volume: 0.009555536074340317,
  height: 0.0742857142857143}
- {id: 4, label: BODY, length: 0.017420814794641113, volume: 0.013675813097221004,
  height: 0.7873015873015872}
- {id: 5, label: ARM_A, length: 0.1561030398650702, volume: 0.10712720259489787, height: 0.7049689440993788}
- {id: 6, label: ARM_B, length: 0.179765419296538, volume: 0.10265626369772946, height: 0.7573129251700679}
- {id: 7, label: HEAD, length: 0.0819252814519633, volume: 0.12597527833786273, height: 0.9064625850340138}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
