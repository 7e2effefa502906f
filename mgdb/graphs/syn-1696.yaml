id: syn-1696
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18779569497216006, volume: 0.10714285714285714,
  height: 0.8051948051948051}
- {id: 1, label: LEG_B, length: 0.23208252993371947, volume: 0.2356760886172651, height: 0.4005359719645433}
- {id: 2, label: BODY, length: 0.08068739003390463, volume: 0.18783422459893048, height: 0.6820887445887445}
- {id: 3, label: HEAD, length: 0.07399823375510114, volume: 0.11688311688311688, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.24827835952531238, volume: 0.24694423223834988,
  height: 0.25748917748917755}
- {id: 5, label: ARM_A, length: 0.1771577917798024, volume: 0.1055194805194805, height: 0.8090145148968679}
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
