id: syn-3976
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4050
nodes:
- {id: 0, label: ARM_B, length: 0.18686008632597823, volume: 0.08196721311475409,
  height: 0.8235762644364792}
- {id: 1, label: HEAD, length: 0.08067583623713047, volume: 0.10752549373951206, height: 0.7592592592592593}
- {id: 2, label: BODY, length: 0.019769367284657523, volume: 0.017167935975216212,
  height: 0.6481481481481481}
- {id: 3, label: BODY_LEGS, length: 0.14330783382837137, volume: 0.3806634826384407,
  height: 0.4829629629629629}
- {id: 4, label: ARM_A, length: 0.17237284900636005, volume: 0.10236220472440943,
  height: 0.7654320987654322}
- {id: 5, label: LEG_B, length: 0.20038386433473993, volume: 0.15735123273525234,
  height: 0.16735253772290812}
- {id: 6, label: LEG_A, length: 0.19663016298276237, volume: 0.15296243707241514,
  height: 0.1530864197530865}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
