id: syn-4023
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1140
nodes:
- {id: 0, label: ARM_B, length: 0.1399280133213001, volume: 0.08215372403757112, height: 0.9227777777777777}
- {id: 1, label: HEAD, length: 0.06938868845870091, volume: 0.11271332186797196, height: 0.9476923076923076}
- {id: 2, label: BODY, length: 0.03692033271481001, volume: 0.06786611985712397, height: 0.84}
- {id: 3, label: LOWBODY, length: 0.06566425428384753, volume: 0.14763857653128723,
  height: 0.7133333333333334}
- {id: 4, label: LEG_A, length: 0.13031402424338145, volume: 0.09644132821801826,
  height: 0.5471794871794872}
- {id: 5, label: LEG_B, length: 0.24499967789638774, volume: 0.22476518057944173,
  height: 0.3072108843537415}
- {id: 6, label: LEG_B, length: 0.05977779145083834, volume: 0.07620055562905147,
  height: 0.6248484848484849}
- {id: 7, label: ARM_A, length: 0.1339676307212066, volume: 0.12845614499272393, height: 0.7115384615384616}
- {id: 8, label: LOWBODY, length: 0.02037347225449411, volume: 0.016007408387352824,
  height: 0.6183333333333333}
- {id: 9, label: LEG_A, length: 0.034027669190532496, volume: 0.01349384839264453,
  height: 0.6977777777777777}
- {id: 10, label: LOWBODY, length: 0.048404267592555256, volume: 0.03347003571901045,
  height: 0.6725}
- {id: 11, label: UNLABELED, length: 0.016234177871945466, volume: 0.0007937557878026194,
  height: 0.7000000000000001}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 7]
- [3, 5]
- [3, 7]
- [3, 8]
- [4, 6]
- [4, 9]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [6, 10]
- [7, 8]
- [7, 10]
- [8, 10]
- [9, 10]
- [9, 11]
- [10, 11]
