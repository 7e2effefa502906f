id: syn-4017
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 780
nodes:
- {id: 0, label: LEG_B, length: 0.09453596583456701, volume: 0.05623836126629422,
  height: 0.13333333333333333}
- {id: 1, label: LEG_A, length: 0.09851019222895328, volume: 0.05623836126629422,
  height: 0.13333333333333333}
- {id: 2, label: LEG_A, length: 0.03561614069518252, volume: 0.039230291744258225,
  height: 0.008333333333333335}
- {id: 3, label: BODY_LEGS, length: 0.26267187477885556, volume: 0.5142147734326505,
  height: 0.5448717948717948}
- {id: 4, label: ARM_B, length: 0.209217858037227, volume: 0.10515207945375543, height: 0.689655172413793}
- {id: 5, label: BODY, length: 0.034995173368557654, volume: 0.03451272501551831,
  height: 0.8366666666666667}
- {id: 6, label: ARM_A, length: 0.17817576567417495, volume: 0.08640595903165735,
  height: 0.6813333333333332}
- {id: 7, label: HEAD, length: 0.08627702938248209, volume: 0.10800744878957169, height: 0.922222222222222}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
