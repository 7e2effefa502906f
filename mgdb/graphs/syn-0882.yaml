id: syn-0882
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09388502249121165, volume: 0.15785407725321887,
  height: 0.9100650593187907}
- {id: 1, label: BODY_ARM, length: 0.11523288448267362, volume: 0.2332188841201717,
  height: 0.6940298507462687}
- {id: 2, label: LEG_B, length: 0.3023901737555753, volume: 0.27038626609442057, height: 0.2531659882406151}
- {id: 3, label: ARM_A, length: 0.2105409793512383, volume: 0.08806866952789699, height: 0.8356604076392232}
- {id: 4, label: LEG_A, length: 0.27795093991930103, volume: 0.25047210300429185,
  height: 0.468407960199005}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
