id: syn-4251
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_A, length: 0.16762529222947994, volume: 0.08636540204583709,
  height: 0.7852444444444444}
- {id: 1, label: BODY, length: 0.020471609117373713, volume: 0.023565971772627214,
  height: 0.7944444444444444}
- {id: 2, label: HEAD, length: 0.07912661048205134, volume: 0.11342742457594197, height: 0.9126984126984127}
- {id: 3, label: BODY_LEGS, length: 0.1361822470320911, volume: 0.3475333419655574,
  height: 0.6196296296296296}
- {id: 4, label: LEG_A, length: 0.19383965944698406, volume: 0.16327851871034568,
  height: 0.2267936507936508}
- {id: 5, label: ARM_B, length: 0.18288411815743622, volume: 0.11044930726401656,
  height: 0.8188505747126439}
- {id: 6, label: LEG_B, length: 0.21987046353458373, volume: 0.15538003366567393,
  height: 0.2178917378917379}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
