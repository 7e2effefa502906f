id: syn-3858
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 600
nodes:
- {id: 0, label: LEG_A, length: 0.2651217690669194, volume: 0.2798583685142313, height: 0.3365625}
- {id: 1, label: LEG_B, length: 0.21281297390955697, volume: 0.23682418629987745,
  height: 0.4309895833333333}
- {id: 2, label: LOWBODY, length: 0.06283426816049724, volume: 0.14326569521993737,
  height: 0.7437499999999999}
- {id: 3, label: BODY, length: 0.014449744234328201, volume: 0.01838485632575242,
  height: 0.8125}
- {id: 4, label: ARM_A, length: 0.18527258659765736, volume: 0.10472558899632305,
  height: 0.7449776785714284}
- {id: 5, label: ARM_B, length: 0.1663307949013363, volume: 0.08838349448454311, height: 0.7435344827586206}
- {id: 6, label: HEAD, length: 0.09317786312970458, volume: 0.12855781015933543, height: 0.8994140625000001}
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
