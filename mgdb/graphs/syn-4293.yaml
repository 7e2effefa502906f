id: syn-4293
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 150
nodes:
- {id: 0, label: HEAD, length: 0.09514158864353046, volume: 0.1496443430412025, height: 0.9221354166666665}
- {id: 1, label: ARM_B, length: 0.17229290302152886, volume: 0.10065762984834249,
  height: 0.728732638888889}
- {id: 2, label: ARM_A, length: 0.15141921516114384, volume: 0.12454704066568244,
  height: 0.7705502717391304}
- {id: 3, label: BODY, length: 0.05837816872620768, volume: 0.11823916252851965, height: 0.7433268229166666}
- {id: 4, label: LEG_B, length: 0.2641376485798013, volume: 0.259025634143068, height: 0.32928240740740733}
- {id: 5, label: LEG_A, length: 0.2586304758677878, volume: 0.2478861897731848, height: 0.330324074074074}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
