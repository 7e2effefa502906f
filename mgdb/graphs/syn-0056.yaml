id: syn-0056
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2253636809041818, volume: 0.23596234988640052, height: 0.4513094330027969}
- {id: 1, label: LOWBODY, length: 0.06098645321368099, volume: 0.13777994157740994,
  height: 0.6666666666666666}
- {id: 2, label: BODY, length: 0.03507791520691841, volume: 0.05858487504057124, height: 0.7964113181504486}
- {id: 3, label: LEG_A, length: 0.24129728180998633, volume: 0.2679324894514768, height: 0.27086078173034683}
- {id: 4, label: ARM_B, length: 0.17308102290190994, volume: 0.07935735150925025,
  height: 0.9003623188405799}
- {id: 5, label: ARM_A, length: 0.19314925812869788, volume: 0.11311262577085363,
  height: 0.7897208803005903}
- {id: 6, label: HEAD, length: 0.07104438783462483, volume: 0.10727036676403766, height: 0.9141583054626533}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [4, 6]
