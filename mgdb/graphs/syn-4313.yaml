id: syn-4313
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 420
nodes:
- {id: 0, label: UNLABELED, length: 0.03539499770242346, volume: 0.006005254597773052,
  height: 0.30907668231611896}
- {id: 1, label: HEAD, length: 0.09978051194244685, volume: 0.15688727636682098, height: 0.9014084507042254}
- {id: 2, label: LEG_A, length: 0.14930841237066736, volume: 0.06305517327661705,
  height: 0.14397496087636935}
- {id: 3, label: ARM_A, length: 0.12078047741408666, volume: 0.1047166270486676, height: 0.7005189028910305}
- {id: 4, label: BODY, length: 0.02885093481558431, volume: 0.027023645689978736,
  height: 0.7727699530516432}
- {id: 5, label: LEG_B, length: 0.07414359643548782, volume: 0.10496684599024148,
  height: 0.4014084507042253}
- {id: 6, label: ARM_B, length: 0.1516020824491277, volume: 0.10321531339922434, height: 0.6346970713167897}
- {id: 7, label: LEG_A, length: 0.13808913174518503, volume: 0.057049918678844, height: 0.12900591957542354}
- {id: 8, label: LEG_B, length: 0.08095177507172824, volume: 0.08982860002502191,
  height: 0.3869885982562039}
- {id: 9, label: BODY_LEGS, length: 0.12109808005326275, volume: 0.287251344926811,
  height: 0.6058808994316777}
edges:
- [0, 2]
- [0, 5]
- [0, 7]
- [0, 8]
- [1, 3]
- [1, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 9]
- [5, 8]
- [5, 9]
- [6, 9]
- [7, 8]
- [8, 9]
