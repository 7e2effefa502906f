id: syn-3871
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 900
nodes:
- {id: 0, label: BODY_LEGS, length: 0.21435748940194047, volume: 0.15462767934580596,
  height: 0.11818181818181818}
- {id: 1, label: BODY_LEGS, length: 0.26557014670456874, volume: 0.5188948085739066,
  height: 0.5653907496012759}
- {id: 2, label: BODY, length: 0.030581238952844737, volume: 0.028497088340973854,
  height: 0.875757575757576}
- {id: 3, label: ARM_A, length: 0.226466557906089, volume: 0.10928013876843018, height: 0.7132706374085686}
- {id: 4, label: ARM_B, length: 0.17033817115616262, volume: 0.07929624581836205,
  height: 0.7318181818181818}
- {id: 5, label: HEAD, length: 0.09268639587839445, volume: 0.10940403915252137, height: 0.9350649350649349}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
