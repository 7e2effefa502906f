id: syn-0202
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18674100045676026, volume: 0.11537775664269156,
  height: 0.8481293595434368}
- {id: 1, label: LEG_B, length: 0.2365997754245577, volume: 0.2451405813469655, height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.06785756668891518, volume: 0.1669143434583606, height: 0.6633593196314671}
- {id: 3, label: HEAD, length: 0.08582770372094531, volume: 0.12280806039350889, height: 0.8909321496512366}
- {id: 4, label: LEG_A, length: 0.2362329532520614, volume: 0.2359864471259585, height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.1867410004567603, volume: 0.11377281103251502, height: 0.8481293595434368}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
