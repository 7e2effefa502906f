id: syn-3868
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 810
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2443113999417501, volume: 0.1688988095238095,
  height: 0.14423076923076925}
- {id: 1, label: BODY_LEGS, length: 0.2364922050094205, volume: 0.4987599206349206,
  height: 0.6190228690228688}
- {id: 2, label: BODY, length: 0.017626404485633396, volume: 0.010912698412698412,
  height: 0.8782051282051283}
- {id: 3, label: ARM_A, length: 0.22134311010985425, volume: 0.11520337301587301,
  height: 0.7378205128205126}
- {id: 4, label: ARM_B, length: 0.17584685294612853, volume: 0.08990575396825397,
  height: 0.7415384615384614}
- {id: 5, label: HEAD, length: 0.10438002750721316, volume: 0.11631944444444443, height: 0.9375}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
