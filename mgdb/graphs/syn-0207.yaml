id: syn-0207
topology: ARM_C+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_C, length: 0.394452899838534, volume: 0.18138733304610083, height: 0.7961643835616438}
- {id: 1, label: LOWBODY, length: 0.06704372649336421, volume: 0.03188280913399397,
  height: 0.6861768368617684}
- {id: 2, label: BODY, length: 0.03113953777608671, volume: 0.020537124802527645,
  height: 0.8538812785388129}
- {id: 3, label: BODY_LEGS, length: 0.3529054485271654, volume: 0.5988797931925894,
  height: 0.31755915317559147}
- {id: 4, label: LOWBODY, length: 0.05128267014022607, volume: 0.06965388481976159,
  height: 0.7345890410958903}
- {id: 5, label: HEAD, length: 0.06942605196395951, volume: 0.08602613815883958, height: 0.9315068493150686}
- {id: 6, label: LOWBODY, length: 0.033749665260664044, volume: 0.011632916846186989,
  height: 0.8328767123287671}
edges:
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 6]
- [5, 6]
