id: syn-0400
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16619703819686257, volume: 0.10971542907959095,
  height: 0.8441722972972974}
- {id: 1, label: LEG_B, length: 0.2544820751800343, volume: 0.24421965317919075, height: 0.2722829212190913}
- {id: 2, label: BODY, length: 0.0747828017664571, volume: 0.1857492218763895, height: 0.6697635135135135}
- {id: 3, label: HEAD, length: 0.08022850359443237, volume: 0.11905291240551356, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.25811254306535114, volume: 0.2336594041796354, height: 0.271995399654974}
- {id: 5, label: ARM_A, length: 0.1661970381968626, volume: 0.10760337927967986, height: 0.8441722972972974}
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
