id: syn-4026
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1230
nodes:
- {id: 0, label: ARM_A, length: 0.17879180422463287, volume: 0.0738628829067763, height: 0.8978021978021979}
- {id: 1, label: HEAD, length: 0.08811080238491478, volume: 0.12186712637581223, height: 0.8999999999999999}
- {id: 2, label: BODY_ARM, length: 0.14242531876106732, volume: 0.3260840737302745,
  height: 0.7214285714285715}
- {id: 3, label: LEG_B, length: 0.2991804951791385, volume: 0.23736904919771915, height: 0.2996677740863788}
- {id: 4, label: LEG_A, length: 0.29149157945024656, volume: 0.24081686778941785,
  height: 0.37973421926910295}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
