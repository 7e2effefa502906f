id: syn-4390
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1590
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1590
nodes:
- {id: 0, label: ARM_B, length: 0.15943208609311704, volume: 0.08011086181866175,
  height: 0.8505185185185185}
- {id: 1, label: LEG_B, length: 0.2598234855854594, volume: 0.2607892305661872, height: 0.2758333333333333}
- {id: 2, label: LOWBODY, length: 0.07416958474648164, volume: 0.18556156790286393,
  height: 0.6866666666666666}
- {id: 3, label: LEG_A, length: 0.2572783878031924, volume: 0.24521578461132376, height: 0.2819858156028368}
- {id: 4, label: BODY, length: 0.015417742121045967, volume: 0.015573445954863405,
  height: 0.8029629629629628}
- {id: 5, label: HEAD, length: 0.07250845025141016, volume: 0.11363336412828297, height: 0.9130158730158731}
- {id: 6, label: ARM_A, length: 0.1613702633992932, volume: 0.09911574501781709, height: 0.743448275862069}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
