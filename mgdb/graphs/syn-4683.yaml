id: syn-4683
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_A, length: 0.15203257450277483, volume: 0.0815025867886331, height: 0.6638039005188764}
- {id: 1, label: HEAD_UPARM, length: 0.1274948190410989, volume: 0.2507310489615356,
  height: 0.8825102880658438}
- {id: 2, label: BODY, length: 0.04893555266741456, volume: 0.04528754592487066, height: 0.7098765432098766}
- {id: 3, label: LEG_B, length: 0.22976489866144584, volume: 0.15730674064632225,
  height: 0.22233344455566678}
- {id: 4, label: BODY_LEGS, length: 0.10576906664908044, volume: 0.20979230711554323,
  height: 0.5601280292638317}
- {id: 5, label: LEG_A, length: 0.2336859302796903, volume: 0.14958386443727972, height: 0.20843621399176956}
- {id: 6, label: LOWARM_A, length: 0.1023171581984952, volume: 0.10579590612581538,
  height: 0.6554183813443073}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
