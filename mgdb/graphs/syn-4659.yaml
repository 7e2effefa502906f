id: syn-4659
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 285
nodes:
- {id: 0, label: LEG_B, length: 0.08088692244512369, volume: 0.12881672533946403,
  height: 0.39999999999999997}
- {id: 1, label: LEG_A, length: 0.12370136006469894, volume: 0.08204612400316115,
  height: 0.14055555555555557}
- {id: 2, label: LEG_A, length: 0.06083814774183955, volume: 0.03074933544076442,
  height: 0.3276767676767676}
- {id: 3, label: ARM_B, length: 0.1510288288453287, volume: 0.09957611897406424, height: 0.7261538461538461}
- {id: 4, label: LOWBODY, length: 0.06552139761449874, volume: 0.04835117465335153,
  height: 0.6088888888888889}
- {id: 5, label: LOWBODY, length: 0.04354023825175035, volume: 0.08226165672821323,
  height: 0.5599999999999999}
- {id: 6, label: BODY, length: 0.05798330425670938, volume: 0.07011997988361234, height: 0.6866666666666665}
- {id: 7, label: LEG_B, length: 0.07462148710361952, volume: 0.13262447014871756,
  height: 0.44239316239316234}
- {id: 8, label: UNLABELED, length: 0.013309566942419963, volume: 0.005244629642934119,
  height: 0.7733333333333333}
- {id: 9, label: HEAD, length: 0.07738244698557124, volume: 0.1344205761908183, height: 0.8933333333333332}
- {id: 10, label: ARM_A, length: 0.09658184782793942, volume: 0.08434513973705007,
  height: 0.7058333333333332}
- {id: 11, label: UNLABELED, length: 0.024655855918190507, volume: 0.009698972627343918,
  height: 0.62}
- {id: 12, label: LEG_A, length: 0.12994859600230999, volume: 0.09174509663050506,
  height: 0.22687830687830682}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 7]
- [1, 2]
- [2, 7]
- [2, 12]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 6]
- [4, 10]
- [4, 11]
- [5, 6]
- [5, 7]
- [6, 8]
- [7, 12]
- [8, 9]
- [8, 10]
- [9, 10]
- [10, 11]
