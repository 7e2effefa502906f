id: syn-4147
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.21288466163207956, volume: 0.11294802274831371,
  height: 0.7668690958164641}
- {id: 1, label: LEG_B, length: 0.20204287663756243, volume: 0.15196402592249703,
  height: 0.18859649122807015}
- {id: 2, label: BODY_LEGS, length: 0.13165092975156795, volume: 0.36701494511308025,
  height: 0.5917543859649123}
- {id: 3, label: UNLABELED, length: 0.015613411084606425, volume: 0.00991932284089406,
  height: 0.7660818713450291}
- {id: 4, label: HEAD, length: 0.07965105551391173, volume: 0.11347705329982806, height: 0.8812865497076021}
- {id: 5, label: LEG_A, length: 0.19595512918495256, volume: 0.15593175505885462,
  height: 0.2226209463051568}
- {id: 6, label: ARM_A, length: 0.16220193619531936, volume: 0.08874487501653221,
  height: 0.8945681511470983}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
