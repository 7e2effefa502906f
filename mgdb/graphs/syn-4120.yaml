id: syn-4120
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 930
nodes:
- {id: 0, label: UNLABELED, length: 0.016939544556036964, volume: 0.001988598700782182,
  height: 0.76875}
- {id: 1, label: UNLABELED, length: 0.02511053561914375, volume: 0.002518891687657431,
  height: 0.7895833333333334}
- {id: 2, label: ARM_B, length: 0.15004878331084312, volume: 0.07490388439612886,
  height: 0.7900862068965518}
- {id: 3, label: BODY, length: 0.019259210632458307, volume: 0.032215298952671355,
  height: 0.7552083333333334}
- {id: 4, label: HEAD, length: 0.07781136454196633, volume: 0.10857748906270716, height: 0.86875}
- {id: 5, label: LOWBODY, length: 0.12422229639327911, volume: 0.3286490786159353,
  height: 0.5878623188405796}
- {id: 6, label: LEG_B, length: 0.20714232296722876, volume: 0.1715497812541429, height: 0.2045731707317073}
- {id: 7, label: ARM_A, length: 0.18707673126520627, volume: 0.10632374386848734,
  height: 0.851010101010101}
- {id: 8, label: LEG_A, length: 0.1923892107138375, volume: 0.17327323346148749, height: 0.24178571428571421}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
