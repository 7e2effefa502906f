id: syn-0061
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17432641531377185, volume: 0.08520037866834965,
  height: 0.8989071038251365}
- {id: 1, label: HEAD, length: 0.08328617154314334, volume: 0.11123382770590091, height: 0.8845173041894354}
- {id: 2, label: LEG_B, length: 0.25036623198970004, volume: 0.2783212369832755, height: 0.29853321829163076}
- {id: 3, label: BODY, length: 0.015545785235429765, volume: 0.018775639002840013,
  height: 0.7395264116575592}
- {id: 4, label: LOWBODY, length: 0.06433859237676683, volume: 0.1702429788576838,
  height: 0.6229508196721312}
- {id: 5, label: LEG_A, length: 0.24599338827441225, volume: 0.2557589144840644, height: 0.24672131147540988}
- {id: 6, label: ARM_A, length: 0.1661434152667759, volume: 0.08046702429788577, height: 0.8536733454766242}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
