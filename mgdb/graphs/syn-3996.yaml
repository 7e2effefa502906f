id: syn-3996
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.12954668465203104, volume: 0.11081898251610357,
  height: 0.6251984126984127}
- {id: 1, label: HEAD_UPARM, length: 0.07479289079973996, volume: 0.16392796108847113,
  height: 0.9142857142857144}
- {id: 2, label: LEG_A, length: 0.26040714972588735, volume: 0.2368870776915998, height: 0.26170212765957435}
- {id: 3, label: BODY, length: 0.07967850388044456, volume: 0.1456553174707506, height: 0.7279365079365078}
- {id: 4, label: LOWBODY, length: 0.02792816753150439, volume: 0.05429209938214802,
  height: 0.5866666666666667}
- {id: 5, label: ARM_B, length: 0.17608516874596544, volume: 0.09057447088208229,
  height: 0.8377551020408164}
- {id: 6, label: LEG_B, length: 0.2515614346644274, volume: 0.19784409096884448, height: 0.26564625850340123}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 6]
