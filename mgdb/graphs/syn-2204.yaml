id: syn-2204
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1605415456891959, volume: 0.09640276941601444, height: 0.8517171717171715}
- {id: 1, label: LEG_B, length: 0.20737748273637455, volume: 0.23735701384708005,
  height: 0.2866666666666667}
- {id: 2, label: BODY, length: 0.0833784679569871, volume: 0.03717639975918122, height: 0.7644444444444444}
- {id: 3, label: LOWBODY, length: 0.06282049239430741, volume: 0.15442504515352198,
  height: 0.6741666666666667}
- {id: 4, label: HEAD, length: 0.1164664136315132, volume: 0.1408037326911499, height: 0.9271428571428569}
- {id: 5, label: LEG_A, length: 0.20887405190242572, volume: 0.23931366646598434,
  height: 0.27092198581560273}
- {id: 6, label: ARM_A, length: 0.1605415456891959, volume: 0.09452137266706802, height: 0.8517171717171715}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
