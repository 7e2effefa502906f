id: syn-4554
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_B, length: 0.17205626680995253, volume: 0.11451696228689512,
  height: 0.8053539019963702}
- {id: 1, label: LEG_B, length: 0.21125585344586179, volume: 0.15799896676425002,
  height: 0.23684210526315785}
- {id: 2, label: BODY_LEGS, length: 0.1375970320547318, volume: 0.3413983123816084,
  height: 0.6189931350114417}
- {id: 3, label: HEAD, length: 0.09824809224309396, volume: 0.12803513001549852, height: 0.8939628482972135}
- {id: 4, label: LEG_A, length: 0.2036864781742755, volume: 0.15946271741002238, height: 0.27515479876160986}
- {id: 5, label: ARM_A, length: 0.17715627727208452, volume: 0.09858791114172549,
  height: 0.8566729323308271}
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
