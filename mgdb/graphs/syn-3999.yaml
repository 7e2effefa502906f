id: syn-3999
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_A, length: 0.16312107457257521, volume: 0.08470744680851064,
  height: 0.7219047619047619}
- {id: 1, label: HEAD, length: 0.07900182457112528, volume: 0.12207446808510639, height: 0.9133333333333332}
- {id: 2, label: BODY, length: 0.014862496370109876, volume: 0.01675531914893617,
  height: 0.8133333333333334}
- {id: 3, label: ARM_B, length: 0.19419514019811254, volume: 0.11117021276595744,
  height: 0.86}
- {id: 4, label: BODY_LEGS, length: 0.1287098666567356, volume: 0.357313829787234,
  height: 0.6333333333333334}
- {id: 5, label: LEG_B, length: 0.21293457356314466, volume: 0.1565159574468085, height: 0.2306306306306306}
- {id: 6, label: LEG_A, length: 0.20717502406819693, volume: 0.15146276595744682,
  height: 0.2153846153846153}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
