id: syn-3930
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2670
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2670
nodes:
- {id: 0, label: LEG_A, length: 0.23268223115609807, volume: 0.23112961998958872,
  height: 0.3299616323683292}
- {id: 1, label: BODY, length: 0.09052510193385704, volume: 0.25780843310775636, height: 0.8002732240437158}
- {id: 2, label: LEG_B, length: 0.1883772811282064, volume: 0.19495054659031752, height: 0.4779713114754098}
- {id: 3, label: ARM_A, length: 0.1863294257132267, volume: 0.11374284226965121, height: 0.7663934426229507}
- {id: 4, label: ARM_B, length: 0.18414107635838697, volume: 0.08719416970327955,
  height: 0.7886039132734002}
- {id: 5, label: HEAD, length: 0.08952004231847707, volume: 0.1140031233732431, height: 0.9259562841530056}
- {id: 6, label: UNLABELED, length: 0.028424841391747824, volume: 0.0011712649661634565,
  height: 0.6885245901639345}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
