id: syn-2122
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2616064178614851, volume: 0.2412595333383674, height: 0.28013833992094866}
- {id: 1, label: ARM_A, length: 0.1826892865987954, volume: 0.12399003246998412, height: 0.717375366568915}
- {id: 2, label: BODY, length: 0.08113277852396598, volume: 0.1712602884542777, height: 0.6022727272727273}
- {id: 3, label: LEG_A, length: 0.25526675117601977, volume: 0.23469002491882499,
  height: 0.2665719696969697}
- {id: 4, label: HEAD_UPARM, length: 0.16971789849489763, volume: 0.22562863399531824,
  height: 0.8267396184062851}
- {id: 5, label: UNLABELED, length: 0.02869462836198213, volume: 0.0024918825039643576,
  height: 0.9825757575757577}
- {id: 6, label: UNLABELED, length: 0.02089223898285404, volume: 0.0006796043192630068,
  height: 0.9611742424242424}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
