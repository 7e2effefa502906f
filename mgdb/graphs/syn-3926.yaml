id: syn-3926
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2550
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2550
nodes:
- {id: 0, label: LEG_A, length: 0.16457511165784713, volume: 0.17002881844380402,
  height: 0.33769063180827885}
- {id: 1, label: LEG_B, length: 0.03711353566373324, volume: 0.010217448257794078,
  height: 0.10714285714285714}
- {id: 2, label: UNLABELED, length: 0.02505702505133965, volume: 0.0026198585276395077,
  height: 0.13529411764705884}
- {id: 3, label: BODY_LEGS, length: 0.12610675653060702, volume: 0.35643175268535493,
  height: 0.658263305322129}
- {id: 4, label: LEG_A, length: 0.14346327971488337, volume: 0.13688760806916425,
  height: 0.31617647058823534}
- {id: 5, label: LEG_B, length: 0.05322001266012292, volume: 0.02174482577940791,
  height: 0.02005347593582889}
- {id: 6, label: UNLABELED, length: 0.020794404845604117, volume: 0.003536809012313335,
  height: 0.09558823529411768}
- {id: 7, label: UNLABELED, length: 0.014766149539407317, volume: 0.007990568509300498,
  height: 0.8088235294117647}
- {id: 8, label: ARM_A, length: 0.18744119396524667, volume: 0.08514540214828398,
  height: 0.7188057040998218}
- {id: 9, label: ARM_B, length: 0.15385892850243593, volume: 0.0978517160073356, height: 0.7358387799564271}
- {id: 10, label: HEAD, length: 0.07360360186877264, volume: 0.10754519255960177,
  height: 0.9065126050420169}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 6]
- [5, 6]
- [7, 8]
- [7, 9]
- [7, 10]
- [9, 10]
