id: syn-3768
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 540
nodes:
- {id: 0, label: ARM_B, length: 0.15973126105974178, volume: 0.10181438454509854,
  height: 0.7546296296296295}
- {id: 1, label: LEG_B, length: 0.21934774589317738, volume: 0.16303354653439495,
  height: 0.21820175438596492}
- {id: 2, label: HEAD, length: 0.07353980636545439, volume: 0.10755776008354001, height: 0.9228395061728395}
- {id: 3, label: BODY, length: 0.017104984565493125, volume: 0.013314188748205193,
  height: 0.8209876543209877}
- {id: 4, label: BODY_LEGS, length: 0.15222709754907154, volume: 0.3615715963973371,
  height: 0.6388888888888888}
- {id: 5, label: LEG_A, length: 0.23052023671522137, volume: 0.1524605142931732, height: 0.20659722222222227}
- {id: 6, label: ARM_A, length: 0.1475288678518402, volume: 0.10024800939825088, height: 0.763354700854701}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
