id: syn-4266
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.17265076511924174, volume: 0.10785060975609757,
  height: 0.7572081575246131}
- {id: 1, label: BODY_LEGS, length: 0.1901675139965882, volume: 0.44131097560975613,
  height: 0.5697563631414182}
- {id: 2, label: LEG_B, length: 0.19677778069019353, volume: 0.10200711382113822,
  height: 0.1778957397577242}
- {id: 3, label: BODY, length: 0.025320581382930845, volume: 0.019817073170731708,
  height: 0.7848101265822783}
- {id: 4, label: LEG_A, length: 0.20914305793676197, volume: 0.11801321138211383,
  height: 0.1790052422963815}
- {id: 5, label: HEAD_UPARM, length: 0.0933271144615907, volume: 0.14824695121951223,
  height: 0.9045358649789029}
- {id: 6, label: ARM_A, length: 0.11261318641269302, volume: 0.06275406504065041,
  height: 0.6964507321916108}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
