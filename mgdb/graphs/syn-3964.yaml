id: syn-3964
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3810
nodes:
- {id: 0, label: LEG_B, length: 0.22194675988859305, volume: 0.21525960611486017,
  height: 0.22496570644718786}
- {id: 1, label: LEG_A, length: 0.2390111981560316, volume: 0.24789973832805398, height: 0.2256369845022326}
- {id: 2, label: BODY, length: 0.09852664372688595, volume: 0.23908552540972317, height: 0.593681917211329}
- {id: 3, label: ARM_B, length: 0.17886690214210982, volume: 0.08593857595372538,
  height: 0.8304398148148148}
- {id: 4, label: HEAD, length: 0.0778142947371511, volume: 0.11981820685855941, height: 0.8073192239858905}
- {id: 5, label: ARM_A, length: 0.15824445688552025, volume: 0.09020796033604185,
  height: 0.8060876968922946}
- {id: 6, label: UNLABELED, length: 0.025589744463708194, volume: 0.0017903869990359453,
  height: 0.9506172839506174}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
