id: syn-4605
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1185
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1185
nodes:
- {id: 0, label: LEG_B, length: 0.2493813059863637, volume: 0.26187683284457475, height: 0.36840958605664487}
- {id: 1, label: LEG_A, length: 0.2283870527092699, volume: 0.23365102639296187, height: 0.42532299741602064}
- {id: 2, label: BODY, length: 0.05769630878738301, volume: 0.13233137829912023, height: 0.8219135802469135}
- {id: 3, label: ARM_A, length: 0.1720015269482683, volume: 0.11708211143695015, height: 0.8206989247311829}
- {id: 4, label: ARM_B, length: 0.16144974658863592, volume: 0.10307917888563049,
  height: 0.805059523809524}
- {id: 5, label: HEAD, length: 0.09555518955861532, volume: 0.14963343108504398, height: 0.9763888888888889}
- {id: 6, label: UNLABELED, length: 0.02037295152888745, volume: 0.001466275659824047,
  height: 0.71}
- {id: 7, label: UNLABELED, length: 0.015155917892576405, volume: 0.0008797653958944282,
  height: 0.7374999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
