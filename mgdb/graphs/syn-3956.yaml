id: syn-3956
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3570
nodes:
- {id: 0, label: LEG_B, length: 0.24203685388169294, volume: 0.23112251789814942,
  height: 0.26346521695358915}
- {id: 1, label: BODY, length: 0.08634706063534499, volume: 0.2119411049574497, height: 0.6496052966641203}
- {id: 2, label: LEG_A, length: 0.234349267308465, volume: 0.2357152505740916, height: 0.2542306178669814}
- {id: 3, label: ARM_B, length: 0.1781992917588098, volume: 0.10401188707280834, height: 0.7371249440214959}
- {id: 4, label: HEAD, length: 0.09367592607398537, volume: 0.12008645143860598, height: 0.8888888888888888}
- {id: 5, label: ARM_A, length: 0.16539160034170194, volume: 0.09712278805889506,
  height: 0.7667147667147665}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
