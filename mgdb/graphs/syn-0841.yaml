id: syn-0841
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18711235296834763, volume: 0.10492374727668845,
  height: 0.8289241622574955}
- {id: 1, label: LEG_B, length: 0.24279024331331547, volume: 0.24087145969498908,
  height: 0.23134728931830376}
- {id: 2, label: BODY, length: 0.07808667160401439, volume: 0.20392156862745098, height: 0.6056644880174292}
- {id: 3, label: HEAD, length: 0.07974115087639576, volume: 0.11799564270152504, height: 0.8194444444444444}
- {id: 4, label: LEG_A, length: 0.23965845050077195, volume: 0.23006535947712417,
  height: 0.23134728931830376}
- {id: 5, label: ARM_A, length: 0.17261113073715476, volume: 0.10222222222222221,
  height: 0.6666666666666667}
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
