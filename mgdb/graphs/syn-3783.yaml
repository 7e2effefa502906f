id: syn-3783
topology: ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 990
nodes:
- {id: 0, label: LEG_B, length: 0.2469870694487668, volume: 0.11482521051288595, height: 0.18235294117647058}
- {id: 1, label: BODY_LEGS, length: 0.19548878609834552, volume: 0.42855320234753763,
  height: 0.5625}
- {id: 2, label: LEG_A, length: 0.25380215432664843, volume: 0.12260780811431488,
  height: 0.1725694444444444}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.15476951446546805, volume: 0.24445011482521053,
  height: 0.8687499999999999}
- {id: 4, label: ARM_A, length: 0.1489524756607712, volume: 0.08956366420005103, height: 0.6797619047619049}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
