id: syn-4486
topology: ARM*2+BODY+HEAD+HEAD_UPARM+LEG*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1815
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1815
nodes:
- {id: 0, label: LOWBODY, length: 0.0901818517463509, volume: 0.24886204481792717,
  height: 0.5569620253164556}
- {id: 1, label: LEG_B, length: 0.19659352417243653, volume: 0.20605742296918766,
  height: 0.22185209860093266}
- {id: 2, label: LEG_A, length: 0.19668272170056098, volume: 0.20063025210084032,
  height: 0.22819021553198765}
- {id: 3, label: ARM_B, length: 0.131061326124736, volume: 0.08070728291316527, height: 0.7979957805907173}
- {id: 4, label: BODY, length: 0.013250339783797735, volume: 0.01523109243697479,
  height: 0.6708860759493671}
- {id: 5, label: HEAD, length: 0.08082627680042916, volume: 0.07746848739495799, height: 0.7721518987341771}
- {id: 6, label: ARM_A, length: 0.1268498746299457, volume: 0.09401260504201679, height: 0.7490368739680793}
- {id: 7, label: HEAD, length: 0.039751019351393205, volume: 0.030637254901960783,
  height: 0.8896925858951173}
- {id: 8, label: HEAD_UPARM, length: 0.051662802993811076, volume: 0.04175420168067227,
  height: 0.8734177215189872}
- {id: 9, label: UNLABELED, length: 0.026094795382556695, volume: 0.0035014005602240898,
  height: 0.949367088607595}
- {id: 10, label: UNLABELED, length: 0.02054478774638652, volume: 0.0007878151260504202,
  height: 0.8291139240506329}
- {id: 11, label: UNLABELED, length: 0.026500679567595477, volume: 0.00035014005602240897,
  height: 0.9848101265822785}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 7]
- [3, 9]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [6, 10]
- [7, 8]
- [7, 9]
- [8, 10]
- [9, 11]
