id: syn-4558
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 555
nodes:
- {id: 0, label: UNLABELED, length: 0.028619350523288924, volume: 0.002537655533726261,
  height: 0.5238095238095237}
- {id: 1, label: UNLABELED, length: 0.04499093072586484, volume: 0.008349705304518664,
  height: 0.6132275132275132}
- {id: 2, label: ARM_A, length: 0.08799939343151748, volume: 0.10617223313686969,
  height: 0.7561904761904761}
- {id: 3, label: LOWARM_B, length: 0.052983025781535235, volume: 0.027832351015062217,
  height: 0.5553571428571428}
- {id: 4, label: LOWBODY, length: 0.040096371446178586, volume: 0.02472167648984938,
  height: 0.6360544217687073}
- {id: 5, label: LOWBODY, length: 0.029816111933458126, volume: 0.032989521938441395,
  height: 0.6019047619047619}
- {id: 6, label: BODY, length: 0.03817740224107536, volume: 0.04854289456450557, height: 0.7357142857142857}
- {id: 7, label: HEAD_UPARM, length: 0.08790386194816258, volume: 0.18696791093647677,
  height: 0.8928571428571429}
- {id: 8, label: LEG_A, length: 0.05135764109637994, volume: 0.09512115258677147,
  height: 0.5347619047619048}
- {id: 9, label: LEG_A, length: 0.1830912792173608, volume: 0.15389652914210872, height: 0.22871572871572873}
- {id: 10, label: LOWBODY, length: 0.03553520753766444, volume: 0.04354944335297971,
  height: 0.642857142857143}
- {id: 11, label: LOWARM_A, length: 0.11287029067218325, volume: 0.11222986247544206,
  height: 0.6698412698412699}
- {id: 12, label: LEG_B, length: 0.20655913344533042, volume: 0.15708906352324822,
  height: 0.2287114845938375}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 8]
- [5, 10]
- [6, 7]
- [6, 10]
- [6, 11]
- [8, 9]
- [8, 10]
- [8, 12]
- [9, 12]
- [10, 11]
