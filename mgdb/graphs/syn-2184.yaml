id: syn-2184
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 0
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24207334911612224, volume: 0.22000859968467823,
  height: 0.2606861126398824}
- {id: 1, label: ARM_B, length: 0.1740085850536299, volume: 0.11566575892217285, height: 0.7054852320675107}
- {id: 2, label: LOWBODY, length: 0.08109839232936535, volume: 0.21929195929482587,
  height: 0.6577314470091834}
- {id: 3, label: LEG_A, length: 0.250737247802133, volume: 0.21391715637093306, height: 0.2634379013025131}
- {id: 4, label: BODY, length: 0.04832245474010196, volume: 0.07273899957001577, height: 0.8048523206751055}
- {id: 5, label: HEAD, length: 0.05376613468026854, volume: 0.09954135015049448, height: 0.9172995780590717}
- {id: 6, label: ARM_A, length: 0.14999383627837903, volume: 0.058836176006879744,
  height: 0.9543678699796843}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
