id: syn-4009
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 540
nodes:
- {id: 0, label: BODY, length: 0.12092090259870605, volume: 0.31106639839034206, height: 0.6713659147869673}
- {id: 1, label: LEG_B, length: 0.22816461299577306, volume: 0.17934272300469487,
  height: 0.2634638922888616}
- {id: 2, label: LEG_A, length: 0.20618961725236343, volume: 0.18940308517773308,
  height: 0.33513931888544884}
- {id: 3, label: ARM_A, length: 0.18105286651292338, volume: 0.09885982562038902,
  height: 0.7322368421052629}
- {id: 4, label: ARM_B, length: 0.17974776540059317, volume: 0.10476190476190476,
  height: 0.7917351973684211}
- {id: 5, label: HEAD, length: 0.0839242352396408, volume: 0.1165660630449363, height: 0.907456140350877}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
