id: syn-2598
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16544951881776743, volume: 0.09399649430324276,
  height: 0.8623655913978493}
- {id: 1, label: BODY, length: 0.07687914646423107, volume: 0.2100131463628396, height: 0.6528104575163399}
- {id: 2, label: UNLABELED, length: 0.010901406649194091, volume: 0.008326029798422436,
  height: 0.7733333333333333}
- {id: 3, label: HEAD, length: 0.07971098775582468, volume: 0.11667397020157755, height: 0.8933333333333334}
- {id: 4, label: LEG_B, length: 0.23873345423693573, volume: 0.24244084136722174,
  height: 0.2667724867724867}
- {id: 5, label: ARM_A, length: 0.18244980642771774, volume: 0.07887817703768624,
  height: 0.9041441441441441}
- {id: 6, label: LEG_A, length: 0.24587567964832927, volume: 0.2496713409290096, height: 0.25842592592592595}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
