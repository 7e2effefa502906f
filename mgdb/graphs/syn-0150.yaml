id: syn-0150
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23396325733179651, volume: 0.09085580304806565,
  height: 0.6765355722492268}
- {id: 1, label: BODY_LEGS, length: 0.40711422893773724, volume: 0.6965123094958968,
  height: 0.35841006063328085}
- {id: 2, label: UNLABELED, length: 0.01889950445586477, volume: 0.009964830011723328,
  height: 0.7808219178082191}
- {id: 3, label: HEAD, length: 0.10943090289338542, volume: 0.10829425556858145, height: 0.8972602739726028}
- {id: 4, label: ARM_A, length: 0.23059210638121613, volume: 0.0943728018757327, height: 0.6874682902080163}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
