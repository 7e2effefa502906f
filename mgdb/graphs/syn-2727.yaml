id: syn-2727
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: squat
nodes:
- {id: 0, label: ARM_C, length: 0.30774222425244696, volume: 0.1747534516765286, height: 0.7491776315789472}
- {id: 1, label: LEG_B, length: 0.22054525838272113, volume: 0.2538461538461538, height: 0.24558423913043476}
- {id: 2, label: LOWBODY, length: 0.062142194126384796, volume: 0.06311637080867849,
  height: 0.5569196428571427}
- {id: 3, label: HEAD, length: 0.04013057752796858, volume: 0.022287968441814594,
  height: 0.8652343749999999}
- {id: 4, label: UNLABELED, length: 0.010774047327696719, volume: 0.0036489151873767252,
  height: 0.5}
- {id: 5, label: HEAD, length: 0.026010851180175064, volume: 0.06646942800788953,
  height: 0.953125}
- {id: 6, label: LOWBODY, length: 0.06033165710105324, volume: 0.138560157790927,
  height: 0.6260416666666666}
- {id: 7, label: BODY, length: 0.04341234579510076, volume: 0.03648915187376725, height: 0.8343749999999999}
- {id: 8, label: LEG_A, length: 0.2289108443064526, volume: 0.2408284023668639, height: 0.24524456521739127}
edges:
- [0, 6]
- [0, 7]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 7]
- [6, 7]
