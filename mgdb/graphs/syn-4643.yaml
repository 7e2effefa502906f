id: syn-4643
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 825
nodes:
- {id: 0, label: ARM_B, length: 0.16056063499801093, volume: 0.09182573891625617,
  height: 0.7525098210388476}
- {id: 1, label: BODY, length: 0.08980102830717261, volume: 0.2189809113300493, height: 0.6514299109235818}
- {id: 2, label: LEG_B, length: 0.23458948277879865, volume: 0.2412253694581281, height: 0.2508790436005626}
- {id: 3, label: UNLABELED, length: 0.014219344625147668, volume: 0.0073121921182266025,
  height: 0.7735583684950773}
- {id: 4, label: HEAD, length: 0.08185424491334499, volume: 0.12007389162561578, height: 0.8982377761231075}
- {id: 5, label: LEG_A, length: 0.22473800427659665, volume: 0.22252155172413796,
  height: 0.278892662344345}
- {id: 6, label: ARM_A, length: 0.17210306627254657, volume: 0.09752155172413794,
  height: 0.8060432829726419}
- {id: 7, label: UNLABELED, length: 0.02213419382838191, volume: 0.000538793103448276,
  height: 0.709915611814346}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
