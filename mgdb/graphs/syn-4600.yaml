id: syn-4600
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 285
nodes:
- {id: 0, label: UNLABELED, length: 0.047217179945256725, volume: 0.002667852378835038,
  height: 0.5156695156695157}
- {id: 1, label: LOWARM_A, length: 0.08492506104562954, volume: 0.08500074107010523,
  height: 0.6129807692307692}
- {id: 2, label: LEG_A, length: 0.26240689484781904, volume: 0.23084333777975397,
  height: 0.26564102564102565}
- {id: 3, label: LOWBODY, length: 0.021055583210226637, volume: 0.024974062546316882,
  height: 0.6025641025641025}
- {id: 4, label: LEG_B, length: 0.2324460241984843, volume: 0.22728620127464058, height: 0.28914348063284234}
- {id: 5, label: BODY, length: 0.06072904160838596, volume: 0.12094264117385504, height: 0.7051282051282051}
- {id: 6, label: HEAD_UPARM, length: 0.09883764521059385, volume: 0.1973469690232696,
  height: 0.8910256410256411}
- {id: 7, label: ARM_A, length: 0.19238256993360414, volume: 0.11093819475322365,
  height: 0.7503770739064857}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
