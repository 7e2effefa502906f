id: syn-0419
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.2279443439858629, volume: 0.2030495831505046, height: 0.2594594594594594}
- {id: 1, label: ARM_B, length: 0.1847236996792905, volume: 0.16169372531812196, height: 0.7263513513513513}
- {id: 2, label: UNLABELED, length: 0.012959971123130704, volume: 0.00877577885037297,
  height: 0.5675675675675675}
- {id: 3, label: BODY, length: 0.0620530885372651, volume: 0.14118034225537515, height: 0.6698841698841701}
- {id: 4, label: HEAD, length: 0.08327845675212539, volume: 0.12340939008336987, height: 0.8910969793322733}
- {id: 5, label: UNLABELED, length: 0.012959971123130713, volume: 0.006252742430890741,
  height: 0.5675675675675675}
- {id: 6, label: ARM_A, length: 0.18472369967929053, volume: 0.16344888108819655,
  height: 0.7263513513513513}
- {id: 7, label: LEG_A, length: 0.23135676911990427, volume: 0.19218955682316805,
  height: 0.2591591591591591}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
