id: syn-4367
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 900
nodes:
- {id: 0, label: ARM_B, length: 0.18948236696538615, volume: 0.11479385610347616,
  height: 0.8227797690163284}
- {id: 1, label: UNLABELED, length: 0.0233352824345822, volume: 0.0006736728644570198,
  height: 0.9866255144032922}
- {id: 2, label: ARM_A, length: 0.1415843899302321, volume: 0.07369981137159795, height: 0.7481798037353594}
- {id: 3, label: BODY, length: 0.021317811921574562, volume: 0.032066828348154136,
  height: 0.7109053497942387}
- {id: 4, label: HEAD, length: 0.08925107241819245, volume: 0.12260846133117759, height: 0.8392641007020093}
- {id: 5, label: LOWBODY, length: 0.06723474793176784, volume: 0.17380759902991108,
  height: 0.5987654320987656}
- {id: 6, label: LEG_A, length: 0.22498374525168713, volume: 0.2355160334141741, height: 0.23116836643406685}
- {id: 7, label: LEG_B, length: 0.24281058314657775, volume: 0.24683373753705204,
  height: 0.24217212381463582}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
