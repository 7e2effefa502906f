id: syn-1339
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13939844580042593, volume: 0.07716132507406409,
  height: 0.8719634703196348}
- {id: 1, label: BODY, length: 0.014585788455521297, volume: 0.011850255857796928,
  height: 0.8371385083713851}
- {id: 2, label: HEAD, length: 0.10066238092452913, volume: 0.12348505251817936, height: 0.9431760527650939}
- {id: 3, label: LEG_B, length: 0.22753469987103248, volume: 0.254915162941018, height: 0.43679697070943313}
- {id: 4, label: LOWBODY, length: 0.07529318366016206, volume: 0.1842176137893886,
  height: 0.7254185692541856}
- {id: 5, label: ARM_A, length: 0.17941010670000687, volume: 0.10059251279288985,
  height: 0.8742216687422167}
- {id: 6, label: LEG_A, length: 0.2631153945883223, volume: 0.24777807702666305, height: 0.30831844351796706}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
