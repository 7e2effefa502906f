id: syn-3340
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD, length: 0.09202039094069712, volume: 0.1347356120362255, height: 0.9144736842105264}
- {id: 1, label: BODY_ARM, length: 0.11481828567076803, volume: 0.25650014607069815,
  height: 0.7100646352723914}
- {id: 2, label: LEG_B, length: 0.32117783462041016, volume: 0.28226701723634234,
  height: 0.2659326888650198}
- {id: 3, label: ARM_A, length: 0.2017619577181826, volume: 0.07981302950628102, height: 0.8371710526315789}
- {id: 4, label: LEG_A, length: 0.2702215310499421, volume: 0.2466841951504528, height: 0.47316207184628234}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
