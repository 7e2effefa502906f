id: syn-4299
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 330
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09019188610433677, volume: 0.16013763896241398,
  height: 0.9010101010101009}
- {id: 1, label: ARM_B, length: 0.16917321811998634, volume: 0.1068025410269984, height: 0.7210998877665543}
- {id: 2, label: BODY, length: 0.016279359779499954, volume: 0.011249338274219164,
  height: 0.7878787878787878}
- {id: 3, label: ARM_A, length: 0.13089028555308665, volume: 0.10825833774483855,
  height: 0.6856060606060607}
- {id: 4, label: LOWBODY, length: 0.06176421518969647, volume: 0.1229486500794071,
  height: 0.7109988776655443}
- {id: 5, label: LEG_A, length: 0.2706546967485864, volume: 0.24126521969295925, height: 0.319356354240075}
- {id: 6, label: LEG_B, length: 0.26104633850480735, volume: 0.24933827421916357,
  height: 0.30549943883277203}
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
