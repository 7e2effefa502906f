id: syn-1341
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1902328692829787, volume: 0.09262208067940553, height: 0.7688577586206896}
- {id: 1, label: HEAD, length: 0.08398840674308941, volume: 0.11252653927813164, height: 0.8793103448275861}
- {id: 2, label: LOWBODY, length: 0.06247870066383017, volume: 0.15313163481953293,
  height: 0.619644723092999}
- {id: 3, label: BODY, length: 0.017818230259930647, volume: 0.010615711252653929,
  height: 0.7327586206896552}
- {id: 4, label: LEG_B, length: 0.24319974275766265, volume: 0.2619426751592357, height: 0.2751436781609196}
- {id: 5, label: ARM_A, length: 0.17523957550502586, volume: 0.07789278131634819,
  height: 0.8745541022592154}
- {id: 6, label: LEG_A, length: 0.22704247478748257, volume: 0.29126857749469215,
  height: 0.2704530087897228}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
