id: syn-3819
topology: HEAD_BODY_ARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2130
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2130
nodes:
- {id: 0, label: LOWARM_A, length: 0.16303130938140642, volume: 0.10943442522389892,
  height: 0.5533783783783783}
- {id: 1, label: LEG_B, length: 0.23203121187886758, volume: 0.11961722488038279,
  height: 0.23082542001460926}
- {id: 2, label: LEG_A, length: 0.05513732388556984, volume: 0.06575880260090788,
  height: 0.5219594594594594}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.22260204413419538, volume: 0.44387191755612815,
  height: 0.7968613775065387}
- {id: 4, label: LEG_A, length: 0.32719811071996063, volume: 0.2613176297386824, height: 0.27330391616105904}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
