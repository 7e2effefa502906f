id: syn-4434
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2640
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2640
nodes:
- {id: 0, label: ARM_A, length: 0.15141415154927762, volume: 0.09531229710427216,
  height: 0.6963824289405686}
- {id: 1, label: BODY_LEGS, length: 0.15617371346557465, volume: 0.37008180755746006,
  height: 0.5697674418604651}
- {id: 2, label: BODY, length: 0.022929253621413598, volume: 0.019997402934683807,
  height: 0.7383720930232558}
- {id: 3, label: LEG_A, length: 0.20017440048710475, volume: 0.16153746266718608,
  height: 0.2093023255813953}
- {id: 4, label: HEAD, length: 0.07523345373985245, volume: 0.10180496039475391, height: 0.8197674418604651}
- {id: 5, label: LEG_B, length: 0.22233154577638012, volume: 0.16530320737566548,
  height: 0.19909245604083947}
- {id: 6, label: ARM_B, length: 0.1717434813603968, volume: 0.08596286196597844, height: 0.8649662415603901}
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
