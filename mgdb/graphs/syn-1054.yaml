id: syn-1054
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
nodes:
- {id: 0, label: LOWARM_A, length: 0.09715960310625386, volume: 0.07930885529157668,
  height: 0.6281094527363184}
- {id: 1, label: LOWBODY, length: 0.06724874318465775, volume: 0.03714902807775378,
  height: 0.7363184079601989}
- {id: 2, label: ARM_B, length: 0.06974268900467874, volume: 0.059611231101511876,
  height: 0.8006396588486141}
- {id: 3, label: BODY, length: 0.020880831791491274, volume: 0.012526997840172787,
  height: 0.7686567164179104}
- {id: 4, label: LEG_A, length: 0.2256136704007575, volume: 0.21736501079913606, height: 0.26738259919912627}
- {id: 5, label: LOWBODY, length: 0.06797922941912049, volume: 0.1150755939524838,
  height: 0.6572139303482586}
- {id: 6, label: HEAD, length: 0.06460395249510928, volume: 0.12190064794816415, height: 0.8945273631840797}
- {id: 7, label: LEG_A, length: 0.017697505902327656, volume: 0.010971922246220303,
  height: 0.5317164179104477}
- {id: 8, label: ARM_A, length: 0.16994526285268924, volume: 0.1649244060475162, height: 0.7149735194992777}
- {id: 9, label: LEG_B, length: 0.1991285118429142, volume: 0.18116630669546435, height: 0.267891312667432}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 9]
