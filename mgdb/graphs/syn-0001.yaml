id: syn-0001
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: t_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1798468652431299, volume: 0.10303030303030303, height: 0.8346581875993642}
- {id: 1, label: LEG_B, length: 0.2443637614880006, volume: 0.24801864801864804, height: 0.2596319723979298}
- {id: 2, label: BODY, length: 0.07771906923601406, volume: 0.20683760683760685, height: 0.6764705882352942}
- {id: 3, label: HEAD, length: 0.07344503644821537, volume: 0.10660450660450661, height: 0.9045045045045047}
- {id: 4, label: LEG_A, length: 0.24477840234151013, volume: 0.23605283605283606,
  height: 0.2596319723979298}
- {id: 5, label: ARM_A, length: 0.17984686524312993, volume: 0.09945609945609947,
  height: 0.8346581875993642}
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
