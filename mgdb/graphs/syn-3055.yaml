id: syn-3055
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: LOWARM_A, length: 0.08730283533991104, volume: 0.01646305125148987,
  height: 0.5915915915915916}
- {id: 1, label: ARM_B, length: 0.06520625450296846, volume: 0.08194278903456496,
  height: 0.761954261954262}
- {id: 2, label: LOWBODY, length: 0.05569200827049813, volume: 0.040673420738974966,
  height: 0.6813063063063064}
- {id: 3, label: LEG_B, length: 0.23640383987700297, volume: 0.2333134684147795, height: 0.2594594594594595}
- {id: 4, label: LOWBODY, length: 0.057874280485495005, volume: 0.13058700834326578,
  height: 0.6081081081081081}
- {id: 5, label: BODY, length: 0.027112945508619455, volume: 0.03523539928486293,
  height: 0.7252252252252254}
- {id: 6, label: HEAD, length: 0.07346935669404618, volume: 0.12313766388557806, height: 0.8910969793322733}
- {id: 7, label: LEG_A, length: 0.21550585686750479, volume: 0.23837902264600716,
  height: 0.27544565842438196}
- {id: 8, label: ARM_A, length: 0.11765069805684579, volume: 0.09095649582836711,
  height: 0.7291666666666667}
- {id: 9, label: UNLABELED, length: 0.013903276448850697, volume: 0.0017878426698450538,
  height: 0.5844594594594594}
- {id: 10, label: UNLABELED, length: 0.049878647948257374, volume: 0.007523837902264601,
  height: 0.5202702702702703}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
