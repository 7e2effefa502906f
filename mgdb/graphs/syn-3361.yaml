id: syn-3361
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.19459732542027747, volume: 0.11487214378862619,
  height: 0.21266968325791855}
- {id: 1, label: LOWARM_A, length: 0.09317008149154882, volume: 0.1040426376367863,
  height: 0.5801614763552481}
- {id: 2, label: LEG_A, length: 0.03248113108547875, volume: 0.04501899416000453,
  height: 0.47058823529411764}
- {id: 3, label: LEG_B, length: 0.045499145121539485, volume: 0.020354935646651924,
  height: 0.3941176470588235}
- {id: 4, label: BODY, length: 0.08234573302721027, volume: 0.18551907920848218, height: 0.6760348583877995}
- {id: 5, label: LEG_A, length: 0.2232978600003459, volume: 0.17678743550490447, height: 0.2480600750938673}
- {id: 6, label: LOWBODY, length: 0.02781236574408611, volume: 0.06316266938821795,
  height: 0.5359477124183006}
- {id: 7, label: HEAD_UPARM, length: 0.10241843618382535, volume: 0.20031751431649372,
  height: 0.888235294117647}
- {id: 8, label: ARM_A, length: 0.19837792192568782, volume: 0.08992459034983273,
  height: 0.791732909379968}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [7, 8]
