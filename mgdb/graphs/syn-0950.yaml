id: syn-0950
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
nodes:
- {id: 0, label: BODY, length: 0.07203337417359484, volume: 0.041085337670118974,
  height: 0.6834224598930482}
- {id: 1, label: ARM_B, length: 0.15294795981826997, volume: 0.06633570144654626,
  height: 0.8154566022213082}
- {id: 2, label: LEG_B, length: 0.2039511429634716, volume: 0.27150560643670285, height: 0.20588235294117652}
- {id: 3, label: LOWBODY, length: 0.0579108693231616, volume: 0.15115980484464606,
  height: 0.5019539284245167}
- {id: 4, label: HEAD, length: 0.08501276049257853, volume: 0.107164255756227, height: 0.7260843731431968}
- {id: 5, label: LEG_A, length: 0.20316255923705862, volume: 0.2579816827869554, height: 0.20588235294117652}
- {id: 6, label: LOWBODY, length: 0.07203337417359486, volume: 0.03808953179833947,
  height: 0.6834224598930482}
- {id: 7, label: ARM_A, length: 0.15294795981826997, volume: 0.06667807926046393,
  height: 0.8154566022213082}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [0, 7]
- [1, 3]
- [1, 4]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [4, 7]
- [6, 7]
