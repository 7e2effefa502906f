id: syn-0062
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2295346997557774, volume: 0.24806201550387597, height: 0.38096978557504885}
- {id: 1, label: LOWBODY, length: 0.08313002124271758, volume: 0.2040816326530612,
  height: 0.6382716049382717}
- {id: 2, label: ARM_B, length: 0.1863863747760715, volume: 0.09650371776617624, height: 0.9162457912457912}
- {id: 3, label: LEG_A, length: 0.21433466243841018, volume: 0.2243315931023572, height: 0.26400759734093066}
- {id: 4, label: BODY, length: 0.017119831721431753, volume: 0.012972630912830248,
  height: 0.7569444444444444}
- {id: 5, label: HEAD, length: 0.08430624148095144, volume: 0.11532985287138112, height: 0.8819444444444445}
- {id: 6, label: ARM_A, length: 0.18518816858464018, volume: 0.09871855719031798,
  height: 0.6354166666666665}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
