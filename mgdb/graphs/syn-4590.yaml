id: syn-4590
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 825
nodes:
- {id: 0, label: ARM_B, length: 0.13562274605734614, volume: 0.08293004839419271,
  height: 0.6438008130081301}
- {id: 1, label: LEG_B, length: 0.24082538273729326, volume: 0.21916703328933862,
  height: 0.2693711630993861}
- {id: 2, label: HEAD_UPARM, length: 0.10054251486915021, volume: 0.19203695556533218,
  height: 0.8902439024390244}
- {id: 3, label: LOWBODY, length: 0.0492607374319884, volume: 0.10082123478515911,
  height: 0.6272357723577235}
- {id: 4, label: BODY, length: 0.050014528941777055, volume: 0.06335239771227454,
  height: 0.7317073170731707}
- {id: 5, label: ARM_A, length: 0.16074397421822603, volume: 0.10888693356797186,
  height: 0.7140454163162321}
- {id: 6, label: LEG_A, length: 0.2629901157442189, volume: 0.23280539668573108, height: 0.26956798979754504}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
