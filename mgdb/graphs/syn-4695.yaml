id: syn-4695
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2625
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2625
nodes:
- {id: 0, label: ARM_A, length: 0.11631326076455131, volume: 0.11241446725317693,
  height: 0.708433734939759}
- {id: 1, label: BODY, length: 0.07787783002354258, volume: 0.16715542521994137, height: 0.6392629340892985}
- {id: 2, label: HEAD, length: 0.0877326682454314, volume: 0.13512294157455448, height: 0.8547129695251595}
- {id: 3, label: LEG_A, length: 0.2570538108765637, volume: 0.2412211444469509, height: 0.2493975903614458}
- {id: 4, label: ARM_B, length: 0.2009487242796957, volume: 0.10737649447326866, height: 0.884203480589023}
- {id: 5, label: LEG_B, length: 0.26007370581021544, volume: 0.23670952703210768,
  height: 0.24963855421686748}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
