id: syn-3311
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: hands_clasped
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
nodes:
- {id: 0, label: ARM_C, length: 0.2916629235992392, volume: 0.20035912882298426, height: 0.7939207811638711}
- {id: 1, label: LEG_B, length: 0.24872323329176402, volume: 0.23835727525486564,
  height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.0539306922008128, volume: 0.029830861909175162, height: 0.8437385907265424}
- {id: 3, label: LOWBODY, length: 0.08400914819004922, volume: 0.18466172381835036,
  height: 0.675544282392729}
- {id: 4, label: HEAD, length: 0.07333638769934944, volume: 0.11723818350324375, height: 0.9083835341365462}
- {id: 5, label: LEG_A, length: 0.24833761501878526, volume: 0.2295528266913809, height: 0.26756080927483517}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
