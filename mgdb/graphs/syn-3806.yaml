id: syn-3806
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1710
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1710
nodes:
- {id: 0, label: ARM_A, length: 0.11813807069577732, volume: 0.11407766990291264,
  height: 0.684873949579832}
- {id: 1, label: LEG_A, length: 0.28660149774134097, volume: 0.24501788451711806,
  height: 0.2804347826086956}
- {id: 2, label: LOWBODY, length: 0.06465651905865151, volume: 0.11318344404701075,
  height: 0.6642857142857144}
- {id: 3, label: BODY, length: 0.031654305858055704, volume: 0.030786918753193667,
  height: 0.7571428571428572}
- {id: 4, label: HEAD_UPARM, length: 0.09949145668368115, volume: 0.17169136433316304,
  height: 0.8928571428571429}
- {id: 5, label: LEG_B, length: 0.28916999903603896, volume: 0.2347981604496679, height: 0.2816770186335403}
- {id: 6, label: ARM_B, length: 0.11028815092645443, volume: 0.0904445579969341, height: 0.6613445378151261}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
