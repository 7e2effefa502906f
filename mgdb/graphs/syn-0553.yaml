id: syn-0553
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22085078451622525, volume: 0.0943956043956044, height: 0.7701369863013697}
- {id: 1, label: BODY_LEGS, length: 0.4441563460114934, volume: 0.7000000000000001,
  height: 0.37773972602739725}
- {id: 2, label: HEAD, length: 0.10717731605216631, volume: 0.10901098901098903, height: 0.909491193737769}
- {id: 3, label: ARM_A, length: 0.22781555342011514, volume: 0.0965934065934066, height: 0.7716016859852476}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
