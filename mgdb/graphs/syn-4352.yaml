id: syn-4352
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 450
nodes:
- {id: 0, label: LEG_B, length: 0.2501831232766322, volume: 0.24097035040431267, height: 0.2708988057825267}
- {id: 1, label: LOWBODY, length: 0.07564707206415071, volume: 0.19110512129380053,
  height: 0.6554054054054054}
- {id: 2, label: ARM_B, length: 0.15671207943756074, volume: 0.0830188679245283, height: 0.8832046332046333}
- {id: 3, label: LEG_A, length: 0.24379320668217586, volume: 0.24797843665768193,
  height: 0.28378378378378377}
- {id: 4, label: BODY, length: 0.015153893826613665, volume: 0.018598382749326146,
  height: 0.7702702702702702}
- {id: 5, label: HEAD, length: 0.09645520051438383, volume: 0.12331536388140162, height: 0.891891891891892}
- {id: 6, label: ARM_A, length: 0.16205542419848307, volume: 0.09501347708894879,
  height: 0.8387698042870457}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
