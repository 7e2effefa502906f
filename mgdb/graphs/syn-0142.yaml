id: syn-0142
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.21229800997153714, volume: 0.10766409413922214,
  height: 0.7363496718335427}
- {id: 1, label: LEG_B, length: 0.28833231887920496, volume: 0.250706808283029, height: 0.2683982683982684}
- {id: 2, label: BODY_ARM, length: 0.0908880071442, volume: 0.20822189959501797, height: 0.6693722943722943}
- {id: 3, label: HEAD_UPARM, length: 0.12014934512585297, volume: 0.20356078551234053,
  height: 0.8951925267714741}
- {id: 4, label: LEG_A, length: 0.288332318879205, volume: 0.2298464124703905, height: 0.2683982683982684}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
