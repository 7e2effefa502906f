id: syn-4044
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1590
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1590
nodes:
- {id: 0, label: ARM_B, length: 0.17440845769709196, volume: 0.10718273167100856,
  height: 0.7686868686868686}
- {id: 1, label: BODY_LEGS, length: 0.1234697619672831, volume: 0.3612455030393251,
  height: 0.466060606060606}
- {id: 2, label: BODY, length: 0.019085839519155864, volume: 0.01339784145887607,
  height: 0.6603535353535354}
- {id: 3, label: LEG_B, length: 0.2087972443867724, volume: 0.16288301699540997, height: 0.21089271089271092}
- {id: 4, label: HEAD, length: 0.08296939606543349, volume: 0.10569408262002232, height: 0.8023569023569023}
- {id: 5, label: LEG_A, length: 0.210372487204291, volume: 0.1680932886738618, height: 0.2025518341307814}
- {id: 6, label: ARM_A, length: 0.18089681315997214, volume: 0.08150353554149609,
  height: 0.8168784620397523}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
