id: syn-0407
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16951113995817874, volume: 0.10377039954980304,
  height: 0.7718651211801897}
- {id: 1, label: LEG_B, length: 0.2704027505399166, volume: 0.26482836240855373, height: 0.27572136403380937}
- {id: 2, label: BODY, length: 0.07331370163384271, volume: 0.1594822734946539, height: 0.6790606653620351}
- {id: 3, label: HEAD, length: 0.08726757331135562, volume: 0.1225661226786719, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.22999369459852756, volume: 0.24220596510973547,
  height: 0.45606414968259273}
- {id: 5, label: ARM_A, length: 0.1695111399581788, volume: 0.10714687675858187, height: 0.7718651211801897}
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
