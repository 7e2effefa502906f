id: syn-4426
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2400
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2400
nodes:
- {id: 0, label: UNLABELED, length: 0.027001956164101656, volume: 0.0010415310506444472,
  height: 0.8935064935064934}
- {id: 1, label: ARM_A, length: 0.14856834084717843, volume: 0.06353339408931129,
  height: 0.8496969696969695}
- {id: 2, label: LEG_A, length: 0.21401267568543114, volume: 0.16625439395911987,
  height: 0.22267975926512512}
- {id: 3, label: BODY, length: 0.02372170681012808, volume: 0.03697435229787788, height: 0.8199134199134198}
- {id: 4, label: LOWBODY, length: 0.12923472887759574, volume: 0.3465694571019398,
  height: 0.6363636363636365}
- {id: 5, label: LEG_B, length: 0.21997262517746305, volume: 0.16664496810311158,
  height: 0.2292207792207792}
- {id: 6, label: HEAD, length: 0.06575879052423966, volume: 0.11196458794427809, height: 0.928210678210678}
- {id: 7, label: ARM_B, length: 0.1717291759138623, volume: 0.10701731545371695, height: 0.8285714285714284}
edges:
- [0, 1]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
