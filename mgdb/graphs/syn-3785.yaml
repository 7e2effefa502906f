id: syn-3785
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1080
nodes:
- {id: 0, label: BODY_ARM, length: 0.10316026446894966, volume: 0.19474946358702513,
  height: 0.6527407407407407}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.13635618047874679, volume: 0.23438091631957592,
  height: 0.8733333333333334}
- {id: 2, label: ARM_A, length: 0.14564421839314134, volume: 0.10450586898901931,
  height: 0.6266666666666667}
- {id: 3, label: LEG_B, length: 0.3077253844241146, volume: 0.2345071311371955, height: 0.2502415458937197}
- {id: 4, label: LEG_A, length: 0.30711395223504756, volume: 0.23185661996718415,
  height: 0.25639506172839494}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
