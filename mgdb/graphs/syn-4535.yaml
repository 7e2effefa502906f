id: syn-4535
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_B, length: 0.31340710387291154, volume: 0.14743856726364016,
  height: 0.2196969696969697}
- {id: 1, label: LEG_A, length: 0.32363314912210106, volume: 0.15826738858808828,
  height: 0.2130987292277615}
- {id: 2, label: FULL, length: 0.36295974700498745, volume: 0.6942940441482717, height: 0.7196969696969697}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
