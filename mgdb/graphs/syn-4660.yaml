id: syn-4660
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 465
nodes:
- {id: 0, label: UNLABELED, length: 0.021331619188055023, volume: 0.0004853359217915829,
  height: 0.675}
- {id: 1, label: UNLABELED, length: 0.013970530293055025, volume: 0.0018720099840532484,
  height: 0.6888888888888889}
- {id: 2, label: UNLABELED, length: 0.01883883020390972, volume: 0.0009706718435831658,
  height: 0.675}
- {id: 3, label: ARM_B, length: 0.16673918889499076, volume: 0.09373916660888858,
  height: 0.7228571428571429}
- {id: 4, label: HEAD, length: 0.09467935798822957, volume: 0.1333980447895722, height: 0.8408333333333333}
- {id: 5, label: ARM_A, length: 0.1899900525328982, volume: 0.10628856687235666, height: 0.8476190476190476}
- {id: 6, label: BODY, length: 0.06902826137273292, volume: 0.1612008597379186, height: 0.5428571428571427}
- {id: 7, label: LEG_A, length: 0.20437387729146583, volume: 0.25057200305068295,
  height: 0.1846491228070175}
- {id: 8, label: LEG_B, length: 0.22104828223466294, volume: 0.251473341191153, height: 0.2992063492063492}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
