id: syn-1366
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 1
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.025981996999422587, volume: 0.0029050574409084907,
  height: 0.5592105263157895}
- {id: 1, label: UNLABELED, length: 0.016183843726950316, volume: 0.0009243364584708833,
  height: 0.5723684210526315}
- {id: 2, label: ARM_B, length: 0.1578220454782698, volume: 0.10656278885514327, height: 0.7454627949183303}
- {id: 3, label: BODY, length: 0.0294839926465117, volume: 0.042915621286148155, height: 0.743421052631579}
- {id: 4, label: UNLABELED, length: 0.011956561033663254, volume: 0.007394691667767067,
  height: 0.7894736842105263}
- {id: 5, label: HEAD, length: 0.08185539658300327, volume: 0.11607024957084378, height: 0.9013157894736841}
- {id: 6, label: LEG_B, length: 0.2536133451979375, volume: 0.24508120956027993, height: 0.28371710526315796}
- {id: 7, label: LOWBODY, length: 0.05587339958358071, volume: 0.12504951802456094,
  height: 0.6447368421052632}
- {id: 8, label: ARM_A, length: 0.12269202128993928, volume: 0.11673048989832298,
  height: 0.7763157894736843}
- {id: 9, label: LEG_A, length: 0.24453739746072162, volume: 0.23636603723755448,
  height: 0.3248746867167919}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 8]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 8]
- [7, 9]
