id: syn-4628
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3165
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3165
nodes:
- {id: 0, label: LEG_A, length: 0.2222626146662683, volume: 0.17200972805659964, height: 0.2736507936507936}
- {id: 1, label: BODY_LEGS, length: 0.12020636361260337, volume: 0.3076866386616553,
  height: 0.7214285714285713}
- {id: 2, label: LEG_B, length: 0.1817692154956843, volume: 0.15432235242095954, height: 0.4105990783410138}
- {id: 3, label: BODY, length: 0.037722155790278204, volume: 0.05866312919153954,
  height: 0.8936507936507937}
- {id: 4, label: ARM_A, length: 0.19133827796137004, volume: 0.11681037659370624,
  height: 0.809677419354839}
- {id: 5, label: ARM_B, length: 0.17914712194618748, volume: 0.08055125654064413,
  height: 0.8605222734254994}
- {id: 6, label: HEAD, length: 0.06755425052760823, volume: 0.10995651853489573, height: 0.9663003663003665}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
