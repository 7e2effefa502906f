id: syn-4661
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.17983538907976301, volume: 0.11032510535821793,
  height: 0.7536140791954745}
- {id: 1, label: BODY_LEGS, length: 0.14374550129437227, volume: 0.3667218543046357,
  height: 0.5523255813953489}
- {id: 2, label: BODY, length: 0.019595274515511924, volume: 0.014900662251655629,
  height: 0.7277131782945737}
- {id: 3, label: LEG_B, length: 0.20336385068912102, volume: 0.15510234798314268,
  height: 0.1875372689326178}
- {id: 4, label: HEAD, length: 0.07344850406806823, volume: 0.11115291992775436, height: 0.8308416389811739}
- {id: 5, label: LEG_A, length: 0.17962498502664506, volume: 0.1446417820590006, height: 0.21987315010570818}
- {id: 6, label: ARM_A, length: 0.20038649532651848, volume: 0.09715532811559302,
  height: 0.8813718581160441}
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
