id: syn-3760
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.13157177845915535, volume: 0.10763534218590397,
  height: 0.6609706083390292}
- {id: 1, label: LEG_B, length: 0.2298130897916574, volume: 0.14606741573033707, height: 0.2047163362952836}
- {id: 2, label: HEAD_UPARM, length: 0.12421501408179823, volume: 0.18309499489274766,
  height: 0.8824333561175665}
- {id: 3, label: BODY_LEGS, length: 0.14099095457434177, volume: 0.33873850868232885,
  height: 0.5914502164502164}
- {id: 4, label: LEG_A, length: 0.24098284431022898, volume: 0.14440755873340141,
  height: 0.1994671994671994}
- {id: 5, label: ARM_A, length: 0.13242631878281827, volume: 0.08005617977528089,
  height: 0.6980519480519481}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
