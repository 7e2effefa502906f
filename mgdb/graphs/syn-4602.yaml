id: syn-4602
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1185
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1185
nodes:
- {id: 0, label: ARM_A, length: 0.12128106097539708, volume: 0.09616653228762002,
  height: 0.711779448621554}
- {id: 1, label: BODY, length: 0.046653070754678505, volume: 0.047496884849373304,
  height: 0.755952380952381}
- {id: 2, label: HEAD_UPARM, length: 0.11082956504414582, volume: 0.2058931320090889,
  height: 0.8941102756892232}
- {id: 3, label: LEG_A, length: 0.20067152329195428, volume: 0.09953822473063109,
  height: 0.1653439153439154}
- {id: 4, label: BODY_LEGS, length: 0.17363009379073951, volume: 0.3670746903173789,
  height: 0.5416666666666665}
- {id: 5, label: LEG_B, length: 0.20311760165484252, volume: 0.11009308803049184,
  height: 0.17507002801120453}
- {id: 6, label: LOWARM_A, length: 0.1138709214431812, volume: 0.07271128051015173,
  height: 0.6519607843137255}
- {id: 7, label: UNLABELED, length: 0.029946163045060942, volume: 0.001026167265264238,
  height: 0.55}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
