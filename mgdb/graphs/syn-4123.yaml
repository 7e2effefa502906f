id: syn-4123
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1020
nodes:
- {id: 0, label: ARM_B, length: 0.15262219857013865, volume: 0.11654861558274306,
  height: 0.6764102564102563}
- {id: 1, label: BODY, length: 0.01961411491585863, volume: 0.010173857050869284,
  height: 0.7733333333333333}
- {id: 2, label: LOWBODY, length: 0.13694308326064628, volume: 0.31165486155827427,
  height: 0.6266666666666666}
- {id: 3, label: HEAD, length: 0.10129758025723444, volume: 0.13857050869285253, height: 0.8933333333333332}
- {id: 4, label: LEG_B, length: 0.23547301929245698, volume: 0.17488731487443657,
  height: 0.22959349593495937}
- {id: 5, label: ARM_A, length: 0.14571227413404167, volume: 0.08860270444301352,
  height: 0.6333333333333333}
- {id: 6, label: LEG_A, length: 0.20833772956962338, volume: 0.1595621377978107, height: 0.2949494949494948}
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
