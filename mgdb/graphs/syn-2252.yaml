id: syn-2252
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1824350362742684, volume: 0.10238583138173302, height: 0.8380526577247888}
- {id: 1, label: LEG_B, length: 0.19623400429741403, volume: 0.2644906323185012, height: 0.27566867989646243}
- {id: 2, label: BODY, length: 0.08119161647080894, volume: 0.04822892271662763, height: 0.6660914581535806}
- {id: 3, label: LOWBODY, length: 0.05056759207970312, volume: 0.09499414519906323,
  height: 0.5655737704918032}
- {id: 4, label: UNLABELED, length: 0.01547511342687372, volume: 0.0034396955503512884,
  height: 0.6775956284153005}
- {id: 5, label: HEAD, length: 0.08696064064730487, volume: 0.12631733021077282, height: 0.859744990892532}
- {id: 6, label: LEG_A, length: 0.19906568480764264, volume: 0.2604654566744731, height: 0.27248560035445274}
- {id: 7, label: ARM_A, length: 0.1880703119959841, volume: 0.09967798594847774, height: 0.840749414519906}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
