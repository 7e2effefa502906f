id: syn-4115
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 780
nodes:
- {id: 0, label: LEG_B, length: 0.20717811634043645, volume: 0.15710241893978386,
  height: 0.24920437249204377}
- {id: 1, label: ARM_B, length: 0.16171392364955595, volume: 0.09701492537313433,
  height: 0.7118018967334035}
- {id: 2, label: HEAD, length: 0.08142193341804627, volume: 0.11837364899639732, height: 0.9031963470319636}
- {id: 3, label: BODY, length: 0.0889635011310123, volume: 0.18347915594441586, height: 0.6855403348554032}
- {id: 4, label: LEG_A, length: 0.215747976540889, volume: 0.1609624292331446, height: 0.2146118721461187}
- {id: 5, label: BODY_LEGS, length: 0.05196675532777293, volume: 0.12892434379825013,
  height: 0.5273972602739726}
- {id: 6, label: ARM_A, length: 0.19300779359228717, volume: 0.15414307771487393,
  height: 0.7432267884322677}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
