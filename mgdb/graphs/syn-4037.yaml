id: syn-4037
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1380
nodes:
- {id: 0, label: ARM_B, length: 0.14898909151830378, volume: 0.08472918449688226,
  height: 0.8644032921810698}
- {id: 1, label: HEAD, length: 0.07144374717767642, volume: 0.10270204181440273, height: 0.8907407407407408}
- {id: 2, label: BODY, length: 0.022567975757583483, volume: 0.027387211150507393,
  height: 0.7784722222222222}
- {id: 3, label: LEG_B, length: 0.19690133032708448, volume: 0.18131800953661814,
  height: 0.33153153153153153}
- {id: 4, label: BODY_LEGS, length: 0.13837042010470155, volume: 0.3249786037412887,
  height: 0.5649305555555555}
- {id: 5, label: LEG_A, length: 0.2144809643222716, volume: 0.16860251864531114, height: 0.2513157894736842}
- {id: 6, label: ARM_A, length: 0.1624094595045695, volume: 0.08326201247096221, height: 0.7354166666666665}
- {id: 7, label: LOWBODY, length: 0.04483701128780927, volume: 0.027020418144027385,
  height: 0.7135416666666666}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
