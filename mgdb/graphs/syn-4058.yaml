id: syn-4058
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2010
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2010
nodes:
- {id: 0, label: ARM_B, length: 0.17777709059313265, volume: 0.10523054040654437,
  height: 0.8170289855072465}
- {id: 1, label: LEG_B, length: 0.1963776204547286, volume: 0.14167079821517103, height: 0.20400563607085342}
- {id: 2, label: HEAD, length: 0.06151090729511976, volume: 0.10733763014377787, height: 0.8128019323671496}
- {id: 3, label: UNLABELED, length: 0.013403445462054452, volume: 0.007312840852751611,
  height: 0.7391304347826088}
- {id: 4, label: BODY_LEGS, length: 0.12342834450867926, volume: 0.34333168071393155,
  height: 0.565059861373661}
- {id: 5, label: LEG_A, length: 0.05648408959582664, volume: 0.04734754586018839,
  height: 0.3271739130434783}
- {id: 6, label: ARM_A, length: 0.15594364495960794, volume: 0.0923401090728805, height: 0.8427267847557702}
- {id: 7, label: LEG_A, length: 0.21507485713085073, volume: 0.15542885473475457,
  height: 0.22568649885583528}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
