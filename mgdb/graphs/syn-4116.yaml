id: syn-4116
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1020
nodes:
- {id: 0, label: ARM_B, length: 0.13421257208186266, volume: 0.10641399416909621,
  height: 0.6142754145638067}
- {id: 1, label: BODY, length: 0.03673171377253386, volume: 0.030612244897959183,
  height: 0.6917808219178082}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.1387087096995032, volume: 0.2410548635038431,
  height: 0.863013698630137}
- {id: 3, label: LOWBODY, length: 0.05497515709947072, volume: 0.09514974821097269,
  height: 0.6095890410958904}
- {id: 4, label: LEG_B, length: 0.2536665594999465, volume: 0.22727272727272727, height: 0.2808219178082191}
- {id: 5, label: ARM_A, length: 0.12356817348005046, volume: 0.06811555791147628,
  height: 0.5669710806697108}
- {id: 6, label: LEG_A, length: 0.25813711436663267, volume: 0.23138086403392527,
  height: 0.32914764079147635}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
