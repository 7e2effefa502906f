id: syn-4278
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.16335346506826318, volume: 0.10216237213518062,
  height: 0.769345238095238}
- {id: 1, label: BODY, length: 0.013202785907062588, volume: 0.011394535802149422,
  height: 0.7777777777777777}
- {id: 2, label: LEG_B, length: 0.24879339486383503, volume: 0.21248219603780913,
  height: 0.26561154177433244}
- {id: 3, label: HEAD_UPARM, length: 0.09915490145191987, volume: 0.16884630325003236,
  height: 0.8958333333333334}
- {id: 4, label: LOWBODY, length: 0.08183970262703524, volume: 0.1883982908196297,
  height: 0.6660493827160493}
- {id: 5, label: ARM_A, length: 0.1488999218796404, volume: 0.0813155509517027, height: 0.6800000000000002}
- {id: 6, label: LEG_A, length: 0.2447558282022438, volume: 0.23540075100349606, height: 0.28582451499118156}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
