id: syn-4594
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: '13_39:15'
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_A, length: 0.11838067103354352, volume: 0.0656095310009229, height: 0.20393192488262912}
- {id: 1, label: LEG_B, length: 0.06999529241467892, volume: 0.025421595771457337,
  height: 0.0277422108408024}
- {id: 2, label: ARM_A, length: 0.1471271088040121, volume: 0.09035992952428895, height: 0.6647887323943662}
- {id: 3, label: UNLABELED, length: 0.054374258345707624, volume: 0.005956875576810136,
  height: 0.11133467471495641}
- {id: 4, label: HEAD_UPARM, length: 0.1340464697500435, volume: 0.2472522862656263,
  height: 0.8802816901408451}
- {id: 5, label: BODY_LEGS, length: 0.1292325543585339, volume: 0.2746035741253461,
  height: 0.4507042253521127}
- {id: 6, label: BODY, length: 0.08946592718233552, volume: 0.11754341807198591, height: 0.676056338028169}
- {id: 7, label: LEG_A, length: 0.10644875811483405, volume: 0.06107894957630673,
  height: 0.21095461658841938}
- {id: 8, label: LOWARM_A, length: 0.09442267029984946, volume: 0.08675224431579831,
  height: 0.602112676056338}
- {id: 9, label: LEG_B, length: 0.056506289696461334, volume: 0.025421595771457337,
  height: 0.05046948356807511}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [0, 7]
- [1, 3]
- [2, 4]
- [2, 6]
- [3, 7]
- [3, 9]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 9]
