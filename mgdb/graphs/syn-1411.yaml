id: syn-1411
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.027439271121415126, volume: 0.0016216216216216215,
  height: 0.491111111111111}
- {id: 1, label: ARM_B, length: 0.1754761511556106, volume: 0.10108108108108106, height: 0.6360153256704982}
- {id: 2, label: LEG_B, length: 0.25470048968783165, volume: 0.26216216216216215,
  height: 0.22549019607843138}
- {id: 3, label: BODY, length: 0.07696601486651503, volume: 0.1912162162162162, height: 0.5895424836601307}
- {id: 4, label: LEG_A, length: 0.2102538586800354, volume: 0.2416216216216216, height: 0.40623306233062334}
- {id: 5, label: HEAD, length: 0.08076095017901345, volume: 0.10824324324324323, height: 0.7826388888888889}
- {id: 6, label: ARM_A, length: 0.17440326430957875, volume: 0.09405405405405404,
  height: 0.829861111111111}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
