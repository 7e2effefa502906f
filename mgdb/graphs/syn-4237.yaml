id: syn-4237
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.17509935543331165, volume: 0.09648648648648649,
  height: 0.7383908045977009}
- {id: 1, label: LEG_B, length: 0.22675709799296606, volume: 0.24675675675675676,
  height: 0.3221621621621621}
- {id: 2, label: UNLABELED, length: 0.013492625139757667, volume: 0.008918918918918918,
  height: 0.7733333333333333}
- {id: 3, label: HEAD, length: 0.08199943153539374, volume: 0.11243243243243244, height: 0.8933333333333334}
- {id: 4, label: LEG_A, length: 0.23627228792287955, volume: 0.24108108108108106,
  height: 0.2495652173913043}
- {id: 5, label: BODY, length: 0.0851388012667319, volume: 0.20527027027027026, height: 0.6533333333333333}
- {id: 6, label: ARM_A, length: 0.18124040070895944, volume: 0.08905405405405405,
  height: 0.815483870967742}
edges:
- [0, 2]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 6]
- [4, 5]
