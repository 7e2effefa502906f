id: syn-1730
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17959504706580945, volume: 0.10417892878163626,
  height: 0.7090909090909093}
- {id: 1, label: LEG_B, length: 0.24075280178080546, volume: 0.26142829115165783,
  height: 0.2922077922077922}
- {id: 2, label: BODY, length: 0.07546303596078931, volume: 0.17284677261134002, height: 0.6761904761904762}
- {id: 3, label: HEAD, length: 0.08546361579631118, volume: 0.12468118501079066, height: 0.8953399541634834}
- {id: 4, label: LEG_A, length: 0.20638794821132445, volume: 0.22787914459485972,
  height: 0.47155225726654293}
- {id: 5, label: ARM_A, length: 0.15960298969026376, volume: 0.10633706101628408,
  height: 0.7524350649350648}
- {id: 6, label: UNLABELED, length: 0.032634359369070054, volume: 0.0009809691975671965,
  height: 0.5909090909090908}
- {id: 7, label: UNLABELED, length: 0.02010020212562635, volume: 0.0016676476358642338,
  height: 0.5892857142857143}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
