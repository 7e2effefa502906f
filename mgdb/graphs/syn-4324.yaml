id: syn-4324
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_B, length: 0.16254257610032008, volume: 0.11840101522842639,
  height: 0.7129543336439887}
- {id: 1, label: BODY, length: 0.042398055977332774, volume: 0.02131979695431472,
  height: 0.7693050193050193}
- {id: 2, label: HEAD_UPARM, length: 0.08656772886493246, volume: 0.14213197969543145,
  height: 0.9049549549549549}
- {id: 3, label: UNLABELED, length: 0.015175795978571379, volume: 0.007106598984771573,
  height: 0.7950450450450449}
- {id: 4, label: BODY_LEGS, length: 0.13623031794479992, volume: 0.34555837563451774,
  height: 0.6216216216216216}
- {id: 5, label: LEG_A, length: 0.18283077528592598, volume: 0.13718274111675127,
  height: 0.25646614356291775}
- {id: 6, label: LEG_B, length: 0.023722875386416514, volume: 0.013451776649746191,
  height: 0.022522522522522518}
- {id: 7, label: ARM_A, length: 0.12176622591369558, volume: 0.051015228426395935,
  height: 0.6760312944523471}
- {id: 8, label: LEG_A, length: 0.1802391129933457, volume: 0.14263959390862943, height: 0.25}
- {id: 9, label: UNLABELED, length: 0.02363696662121896, volume: 0.00901015228426396,
  height: 0.03490990990990991}
- {id: 10, label: LEG_B, length: 0.024889568933440732, volume: 0.012182741116751269,
  height: 0.018918918918918923}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 7]
- [2, 3]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [5, 9]
- [6, 9]
- [8, 9]
- [8, 10]
- [9, 10]
