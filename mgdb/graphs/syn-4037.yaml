id: syn-4037
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1560
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1560
nodes:
- {id: 0, label: ARM_B, length: 0.15124994144433654, volume: 0.07762906309751434,
  height: 0.7967365967365968}
- {id: 1, label: LEG_B, length: 0.22612186438778747, volume: 0.2118546845124283, height: 0.24681818181818183}
- {id: 2, label: BODY, length: 0.01467436079772311, volume: 0.02345442957297642, height: 0.6929292929292931}
- {id: 3, label: HEAD, length: 0.08605709624359896, volume: 0.1112810707456979, height: 0.862878787878788}
- {id: 4, label: LOWBODY, length: 0.031016473093190815, volume: 0.06998087954110899,
  height: 0.44848484848484854}
- {id: 5, label: UNLABELED, length: 0.01589563593197543, volume: 0.0076481835564053535,
  height: 0.4202020202020203}
- {id: 6, label: LOWBODY, length: 0.06800591919351477, volume: 0.15844486934353091,
  height: 0.5536796536796538}
- {id: 7, label: ARM_A, length: 0.15443192739306552, volume: 0.08349267049075844,
  height: 0.7858585858585859}
- {id: 8, label: LEG_A, length: 0.2525467815148074, volume: 0.25621414913957935, height: 0.22804792107117688}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [2, 7]
- [4, 5]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
