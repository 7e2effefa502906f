id: syn-3342
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16401001944668717, volume: 0.09720629940264285,
  height: 0.7066666666666667}
- {id: 1, label: HEAD, length: 0.08061460430142946, volume: 0.12417787968382307, height: 0.90625}
- {id: 2, label: BODY, length: 0.01849842383283591, volume: 0.0174983406745912, height: 0.7937500000000001}
- {id: 3, label: LOWBODY, length: 0.06695726036327729, volume: 0.14022808181982743,
  height: 0.6993589743589744}
- {id: 4, label: ARM_A, length: 0.20486075561910114, volume: 0.10951547698063113,
  height: 0.8641447368421052}
- {id: 5, label: BODY_LEGS, length: 0.25299686264488563, volume: 0.3019368852953599,
  height: 0.28970125786163514}
- {id: 6, label: LEG_A, length: 0.21206207379178338, volume: 0.20943703614312434,
  height: 0.4464430894308944}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
