id: syn-4691
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1905
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1905
nodes:
- {id: 0, label: LEG_B, length: 0.26081650695415926, volume: 0.24736216376876205,
  height: 0.26107594936708867}
- {id: 1, label: LEG_A, length: 0.2499333316723987, volume: 0.2199435280130777, height: 0.2558577969297064}
- {id: 2, label: BODY, length: 0.08702394268053071, volume: 0.16072224699063753, height: 0.6463142218912881}
- {id: 3, label: ARM_B, length: 0.16571357276930182, volume: 0.11591618368256798,
  height: 0.7735081374321879}
- {id: 4, label: HEAD_UPARM, length: 0.0990460217548335, volume: 0.165923614207163,
  height: 0.8854097268487674}
- {id: 5, label: ARM_A, length: 0.1374666241687759, volume: 0.09013226333779163, height: 0.6659328563566317}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
