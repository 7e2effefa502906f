id: syn-0210
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1856307753745559, volume: 0.1266091170679994, height: 0.8868534482758622}
- {id: 1, label: LEG_B, length: 0.22348823264139997, volume: 0.25655005300620926,
  height: 0.2402450090744101}
- {id: 2, label: LOWBODY, length: 0.05897695012597795, volume: 0.05012872936543995,
  height: 0.5133228840125391}
- {id: 3, label: BODY, length: 0.06422424092520504, volume: 0.1340299863698319, height: 0.5954433497536945}
- {id: 4, label: HEAD, length: 0.06532458530942084, volume: 0.07299712252006663, height: 0.843501326259947}
- {id: 5, label: LEG_A, length: 0.2167244402488843, volume: 0.24322277752536725, height: 0.2402450090744101}
- {id: 6, label: ARM_A, length: 0.18563077537455594, volume: 0.11646221414508556,
  height: 0.8868534482758622}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
