id: syn-1342
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17101138384647752, volume: 0.08110661268556005,
  height: 0.9117943548387094}
- {id: 1, label: LEG_B, length: 0.24478663472646406, volume: 0.2704453441295546, height: 0.29865679824561403}
- {id: 2, label: BODY, length: 0.02018838085977692, volume: 0.0203778677462888, height: 0.7578125}
- {id: 3, label: HEAD, length: 0.08086555944757218, volume: 0.10080971659919029, height: 0.8906249999999999}
- {id: 4, label: LOWBODY, length: 0.07056761526181277, volume: 0.17840755735492578,
  height: 0.6320684523809523}
- {id: 5, label: LEG_A, length: 0.2370334204313766, volume: 0.2632928475033738, height: 0.26145833333333335}
- {id: 6, label: ARM_A, length: 0.17554700542651996, volume: 0.08556005398110661,
  height: 0.8615301724137929}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
