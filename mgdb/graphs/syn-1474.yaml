id: syn-1474
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.11781282651666419, volume: 0.10268824054019621,
  height: 0.7115384615384616}
- {id: 1, label: BODY, length: 0.07336611487527674, volume: 0.11135176455599438, height: 0.6676528599605521}
- {id: 2, label: LEG_B, length: 0.3137219870412897, volume: 0.2709899350235699, height: 0.26651873767258377}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11114666830351126, volume: 0.17416231367053125,
  height: 0.8839406207827261}
- {id: 4, label: LEG_A, length: 0.25520402701020284, volume: 0.24308829150210218,
  height: 0.4677843523997369}
- {id: 5, label: ARM_A, length: 0.12874837625305527, volume: 0.09771945470760605,
  height: 0.7070512820512822}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
