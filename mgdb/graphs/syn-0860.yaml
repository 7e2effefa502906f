id: syn-0860
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.023781494449812885, volume: 0.000684814244136278,
  height: 0.47946859903381644}
- {id: 1, label: ARM_B, length: 0.17032765076186604, volume: 0.10700222564629344,
  height: 0.6729641131815045}
- {id: 2, label: HEAD, length: 0.08608906859528938, volume: 0.12942989214175654, height: 0.8908514492753624}
- {id: 3, label: LEG_B, length: 0.24459601169690967, volume: 0.24721794213319634,
  height: 0.2698412698412698}
- {id: 4, label: BODY, length: 0.07089787691663757, volume: 0.1672658791302859, height: 0.6671497584541063}
- {id: 5, label: LEG_A, length: 0.222559586976785, volume: 0.24653312788906007, height: 0.2954292084726867}
- {id: 6, label: ARM_A, length: 0.18174831060269955, volume: 0.10186611881527136,
  height: 0.749033816425121}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
