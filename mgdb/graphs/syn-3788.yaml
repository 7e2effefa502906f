id: syn-3788
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1170
nodes:
- {id: 0, label: UNLABELED, length: 0.02735698742868513, volume: 0.0011723329425556857,
  height: 0.5383333333333332}
- {id: 1, label: UNLABELED, length: 0.01606900396701835, volume: 0.0002605184316790413,
  height: 0.5488888888888889}
- {id: 2, label: ARM_A, length: 0.14070883931817124, volume: 0.08571056402240458,
  height: 0.69530303030303}
- {id: 3, label: BODY, length: 0.0169005719942689, volume: 0.021623029829360426, height: 0.7699999999999999}
- {id: 4, label: HEAD, length: 0.09032044576139314, volume: 0.1267422170118536, height: 0.8933333333333334}
- {id: 5, label: LEG_A, length: 0.2633484425153943, volume: 0.2639051712908688, height: 0.2696598639455782}
- {id: 6, label: LOWBODY, length: 0.01206062434017974, volume: 0.01797577178585385,
  height: 0.6}
- {id: 7, label: LOWBODY, length: 0.06093379666686204, volume: 0.11098085189527158,
  height: 0.6866666666666666}
- {id: 8, label: ARM_B, length: 0.03660732578062169, volume: 0.07932786244626806,
  height: 0.7961904761904762}
- {id: 9, label: LEG_B, length: 0.2497730030116984, volume: 0.22430636967565454, height: 0.29481481481481486}
- {id: 10, label: LOWARM_A, length: 0.08592095921570707, volume: 0.06799531066822978,
  height: 0.6142857142857143}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [5, 6]
- [5, 9]
- [6, 7]
- [6, 9]
- [6, 10]
- [7, 8]
- [7, 10]
