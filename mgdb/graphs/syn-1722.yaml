id: syn-1722
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2512632837113406, volume: 0.25360704948194057, height: 0.2834467120181406}
- {id: 1, label: ARM_B, length: 0.17612999220260753, volume: 0.1046770601336303, height: 0.8627450980392156}
- {id: 2, label: LOWBODY, length: 0.0694222285433916, volume: 0.18020722378231824,
  height: 0.6481481481481483}
- {id: 3, label: LEG_A, length: 0.25056159370646225, volume: 0.2333688389658178, height: 0.2708333333333334}
- {id: 4, label: BODY, length: 0.015812710263202023, volume: 0.018398373196475262,
  height: 0.7544581618655692}
- {id: 5, label: HEAD, length: 0.07905983434135865, volume: 0.1197830928633679, height: 0.8698559670781894}
- {id: 6, label: ARM_A, length: 0.15775035723163724, volume: 0.0899583615764501, height: 0.690222789839648}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
