id: syn-3973
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4110
nodes:
- {id: 0, label: LEG_B, length: 0.22850178197473606, volume: 0.243232044198895, height: 0.2926829268292682}
- {id: 1, label: LEG_A, length: 0.23474617715102872, volume: 0.23964088397790054,
  height: 0.27303030303030296}
- {id: 2, label: LOWBODY, length: 0.08136298480006145, volume: 0.20248618784530387,
  height: 0.6466666666666666}
- {id: 3, label: ARM_B, length: 0.16227524851041839, volume: 0.09392265193370165,
  height: 0.8573333333333332}
- {id: 4, label: HEAD, length: 0.11304853602222348, volume: 0.12790055248618784, height: 0.8956666666666665}
- {id: 5, label: BODY, length: 0.010472436555048661, volume: 0.013397790055248618,
  height: 0.7599999999999999}
- {id: 6, label: ARM_A, length: 0.15570501798145092, volume: 0.0755524861878453, height: 0.8456790123456791}
- {id: 7, label: UNLABELED, length: 0.013887817005032402, volume: 0.0038674033149171264,
  height: 0.9822222222222222}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
