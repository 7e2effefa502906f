id: syn-1739
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18398300262876885, volume: 0.09662751042061385,
  height: 0.7939784946236558}
- {id: 1, label: BODY, length: 0.09378758290317941, volume: 0.2024441076165214, height: 0.6674509803921568}
- {id: 2, label: HEAD, length: 0.08212864940722461, volume: 0.11803713527851457, height: 0.8991666666666666}
- {id: 3, label: LEG_B, length: 0.21024254176096976, volume: 0.24791587722622202,
  height: 0.3924786324786325}
- {id: 4, label: ARM_A, length: 0.1849509701522317, volume: 0.10846911708980674, height: 0.7408333333333333}
- {id: 5, label: LEG_A, length: 0.24490725314762554, volume: 0.2265062523683213, height: 0.26231884057971006}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
