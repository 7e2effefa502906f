id: syn-4421
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2520
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2520
nodes:
- {id: 0, label: ARM_A, length: 0.1225527361302917, volume: 0.07554963357761493, height: 0.6690789473684211}
- {id: 1, label: BODY, length: 0.02645470806336597, volume: 0.02185209860093271, height: 0.775219298245614}
- {id: 2, label: HEAD, length: 0.09632920683073566, volume: 0.13684210526315788, height: 0.8947368421052632}
- {id: 3, label: LOWBODY, length: 0.08211165221914916, volume: 0.19253830779480346,
  height: 0.6584795321637429}
- {id: 4, label: ARM_B, length: 0.1854321310124724, volume: 0.10699533644237175, height: 0.886629452418926}
- {id: 5, label: LEG_A, length: 0.24675510535467648, volume: 0.23717521652231846,
  height: 0.2766081871345028}
- {id: 6, label: LEG_B, length: 0.24036446038930867, volume: 0.22904730179880078,
  height: 0.2831937799043061}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
