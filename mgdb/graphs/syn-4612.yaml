id: syn-4612
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_A, length: 0.13537233109536392, volume: 0.10216124511322562,
  height: 0.6590579710144928}
- {id: 1, label: LEG_A, length: 0.22844388959733156, volume: 0.16589215903223425,
  height: 0.2260658914728682}
- {id: 2, label: BODY_LEGS, length: 0.12875381485267504, volume: 0.285240097366674,
  height: 0.6064236111111111}
- {id: 3, label: LEG_B, length: 0.20755755120193045, volume: 0.1334366010179243, height: 0.21399572649572646}
- {id: 4, label: BODY, length: 0.042824379632738635, volume: 0.06926311130781145,
  height: 0.8120370370370369}
- {id: 5, label: HEAD_UPARM, length: 0.06745352702842043, volume: 0.1453123847458877,
  height: 0.9312499999999999}
- {id: 6, label: ARM_B, length: 0.18959450659153992, volume: 0.09869440141624251,
  height: 0.7809027777777775}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
