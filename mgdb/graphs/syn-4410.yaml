id: syn-4410
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1920
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1920
nodes:
- {id: 0, label: LEG_B, length: 0.22746909552831837, volume: 0.16967832884787903,
  height: 0.21731601731601732}
- {id: 1, label: BODY_LEGS, length: 0.1371750519696392, volume: 0.3480712546456491,
  height: 0.6360173160173159}
- {id: 2, label: ARM_B, length: 0.18699967815232862, volume: 0.10829168268614635,
  height: 0.8116883116883117}
- {id: 3, label: LEG_A, length: 0.2305797433068905, volume: 0.16019479687299756, height: 0.21764069264069263}
- {id: 4, label: BODY, length: 0.01864654303188389, volume: 0.012943739587338202,
  height: 0.8066378066378066}
- {id: 5, label: HEAD, length: 0.0743792344554798, volume: 0.11534025374855825, height: 0.9149659863945577}
- {id: 6, label: ARM_A, length: 0.12475065355545951, volume: 0.08547994361143149,
  height: 0.7227158806106173}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
