id: syn-3854
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 480
nodes:
- {id: 0, label: LEG_B, length: 0.24997176382514508, volume: 0.24417358692740423,
  height: 0.3021181716833889}
- {id: 1, label: LEG_A, length: 0.2264169855842123, volume: 0.2555585320117868, height: 0.4587664587664588}
- {id: 2, label: BODY, length: 0.06489180715991644, volume: 0.15282614519153495, height: 0.7258974358974358}
- {id: 3, label: ARM_B, length: 0.058044404626382794, volume: 0.08625770158049827,
  height: 0.7746153846153847}
- {id: 4, label: ARM_A, length: 0.16867158035433705, volume: 0.10005357621216181,
  height: 0.7111405835543766}
- {id: 5, label: HEAD, length: 0.09444728522955442, volume: 0.1358156978301634, height: 0.8927884615384615}
- {id: 6, label: UNLABELED, length: 0.030684986777428886, volume: 0.00964371818912403,
  height: 0.6871794871794872}
- {id: 7, label: UNLABELED, length: 0.02768382821333132, volume: 0.0029466916688990086,
  height: 0.6923076923076923}
- {id: 8, label: LOWARM_A, length: 0.0791873582296916, volume: 0.012724350388427539,
  height: 0.5824175824175823}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
