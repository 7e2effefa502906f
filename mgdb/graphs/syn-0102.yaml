id: syn-0102
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
nodes:
- {id: 0, label: ARM_A, length: 0.17757684326210546, volume: 0.1047818134308858, height: 0.8222128378378378}
- {id: 1, label: LEG_B, length: 0.25278114192018836, volume: 0.2342565978573295, height: 0.2738554881412024}
- {id: 2, label: BODY, length: 0.09062242462135885, volume: 0.234779200418082, height: 0.7162162162162162}
- {id: 3, label: HEAD_UPARM, length: 0.2299032295059161, volume: 0.2021165403710478,
  height: 0.9663733500942803}
- {id: 4, label: LEG_A, length: 0.24911636069043136, volume: 0.22406584792265483,
  height: 0.2738554881412024}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
