id: syn-3797
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1410
nodes:
- {id: 0, label: ARM_A, length: 0.1534145144710865, volume: 0.10524980978950037, height: 0.6945514584479912}
- {id: 1, label: LEG_A, length: 0.20206158042595132, volume: 0.10994166878011664,
  height: 0.16207495656490445}
- {id: 2, label: BODY_LEGS, length: 0.1919630505824618, volume: 0.4331727111336545,
  height: 0.576081223628692}
- {id: 3, label: HEAD, length: 0.09612221113888664, volume: 0.14760334770479328, height: 0.8979895755770663}
- {id: 4, label: ARM_B, length: 0.1536578499685321, volume: 0.09789500380420997, height: 0.6760644418872268}
- {id: 5, label: LEG_B, length: 0.20278079341308158, volume: 0.10613745878772507,
  height: 0.16698631888505308}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
