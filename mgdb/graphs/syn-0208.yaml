id: syn-0208
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.023122477972167873, volume: 0.001317838744459087,
  height: 0.9784946236559141}
- {id: 1, label: UNLABELED, length: 0.016757897324193687, volume: 0.0010183299389002036,
  height: 0.9731182795698926}
- {id: 2, label: ARM_B, length: 0.17481368609717554, volume: 0.10878159817898646,
  height: 0.8079450418160097}
- {id: 3, label: LEG_B, length: 0.22842216455747574, volume: 0.24643584521384926,
  height: 0.2387908297829174}
- {id: 4, label: BODY, length: 0.06551220193202448, volume: 0.16838385048520427, height: 0.5920303605313094}
- {id: 5, label: HEAD, length: 0.08286123614342687, volume: 0.12525458248472504, height: 0.7951329937747595}
- {id: 6, label: LEG_A, length: 0.22806802087961747, volume: 0.2378698933748652, height: 0.2387908297829174}
- {id: 7, label: ARM_A, length: 0.18044231509391837, volume: 0.11093806157901041,
  height: 0.6469534050179211}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
