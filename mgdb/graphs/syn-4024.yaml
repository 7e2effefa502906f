id: syn-4024
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 990
nodes:
- {id: 0, label: LEG_B, length: 0.06505601327392167, volume: 0.030327004219409287,
  height: 0.04875406283856991}
- {id: 1, label: LEG_A, length: 0.15392108564671683, volume: 0.14240506329113925,
  height: 0.3169014084507043}
- {id: 2, label: BODY_LEGS, length: 0.1274264167286221, volume: 0.34810126582278483,
  height: 0.6549295774647887}
- {id: 3, label: LEG_A, length: 0.17684995897402478, volume: 0.15796413502109707,
  height: 0.32863849765258224}
- {id: 4, label: ARM_B, length: 0.18187256369007432, volume: 0.10245253164556962,
  height: 0.7869718309859156}
- {id: 5, label: BODY, length: 0.015223862379968327, volume: 0.01239451476793249,
  height: 0.8169014084507042}
- {id: 6, label: HEAD, length: 0.07932155134660225, volume: 0.107331223628692, height: 0.915492957746479}
- {id: 7, label: ARM_A, length: 0.17267445399834314, volume: 0.09770569620253165,
  height: 0.7313883299798792}
- {id: 8, label: UNLABELED, length: 0.027654093961726682, volume: 0.001318565400843882,
  height: 0.5859154929577466}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
