id: syn-4376
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1170
nodes:
- {id: 0, label: ARM_A, length: 0.1561269534339206, volume: 0.08293140407288316, height: 0.829737335834897}
- {id: 1, label: HEAD, length: 0.08448502890684834, volume: 0.1217845659163987, height: 0.8475609756097561}
- {id: 2, label: BODY, length: 0.021390973569149863, volume: 0.02438370846730975,
  height: 0.7378048780487805}
- {id: 3, label: LEG_A, length: 0.2464897810771679, volume: 0.24222936763129688, height: 0.2636733185513673}
- {id: 4, label: LOWBODY, length: 0.08603893705578464, volume: 0.20163451232583063,
  height: 0.6214729794356768}
- {id: 5, label: ARM_B, length: 0.1654452584405899, volume: 0.09137191854233653, height: 0.8532229965156793}
- {id: 6, label: LEG_B, length: 0.24002306751653887, volume: 0.23566452304394425,
  height: 0.23948391657829615}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
