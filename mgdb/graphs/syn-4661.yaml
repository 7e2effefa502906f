id: syn-4661
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 645
nodes:
- {id: 0, label: LEG_B, length: 0.24712899356767312, volume: 0.23437978560490047,
  height: 0.25320512820512825}
- {id: 1, label: BODY, length: 0.07840715518261797, volume: 0.1860643185298622, height: 0.6547888386123681}
- {id: 2, label: ARM_B, length: 0.19048934788468172, volume: 0.10428790199081164,
  height: 0.7652930402930402}
- {id: 3, label: LEG_A, length: 0.22761939316283536, volume: 0.25497702909647785,
  height: 0.2973137973137973}
- {id: 4, label: HEAD, length: 0.08736506993010947, volume: 0.1254977029096478, height: 0.890491452991453}
- {id: 5, label: ARM_A, length: 0.16899004027208228, volume: 0.09479326186830016,
  height: 0.8261752136752136}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
