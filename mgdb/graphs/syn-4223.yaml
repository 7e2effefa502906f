id: syn-4223
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 450
nodes:
- {id: 0, label: ARM_A, length: 0.17215998946439642, volume: 0.07620528771384137,
  height: 0.8946754760979402}
- {id: 1, label: BODY, length: 0.02155281777617319, volume: 0.027216174183514776,
  height: 0.779116465863454}
- {id: 2, label: HEAD, length: 0.07786390805364474, volume: 0.11482633488854328, height: 0.8855421686746988}
- {id: 3, label: LOWBODY, length: 0.0965732294720062, volume: 0.25, height: 0.6506024096385543}
- {id: 4, label: LEG_A, length: 0.22424617209091696, volume: 0.21215655780196993,
  height: 0.2651494868362338}
- {id: 5, label: ARM_B, length: 0.16057996381443201, volume: 0.10523587350959046,
  height: 0.8092369477911648}
- {id: 6, label: LEG_B, length: 0.24702391932843049, volume: 0.21435977190254019,
  height: 0.4254408940108261}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
