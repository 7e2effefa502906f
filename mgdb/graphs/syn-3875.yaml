id: syn-3875
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1020
nodes:
- {id: 0, label: UNLABELED, length: 0.04271300974112872, volume: 0.008636246455271978,
  height: 0.21693121693121692}
- {id: 1, label: BODY_LEGS, length: 0.14818112104243786, volume: 0.09074503738076824,
  height: 0.11555555555555554}
- {id: 2, label: LEG_B, length: 0.05168270691484133, volume: 0.033900489816963135,
  height: 0.2962962962962963}
- {id: 3, label: BODY_LEGS, length: 0.2081058963107385, volume: 0.5091518432585718,
  height: 0.6597222222222223}
- {id: 4, label: LEG_A, length: 0.047719466502805216, volume: 0.03248259860788864,
  height: 0.2962962962962963}
- {id: 5, label: ARM_A, length: 0.19719792625868007, volume: 0.10531064707398814,
  height: 0.7283452807646356}
- {id: 6, label: ARM_B, length: 0.2045333665701506, volume: 0.09796339262696573, height: 0.7379032258064516}
- {id: 7, label: HEAD, length: 0.09986650665921767, volume: 0.12180974477958238, height: 0.9251089324618738}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 7]
- [6, 7]
