id: syn-3409
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24979385572692187, volume: 0.11170148532785895,
  height: 0.8232323232323232}
- {id: 1, label: BODY_LEGS, length: 0.3805833242021885, volume: 0.6549933582900616,
  height: 0.2996137849079026}
- {id: 2, label: HEAD, length: 0.11932637529440925, volume: 0.12311315058567805, height: 0.746943115364168}
- {id: 3, label: ARM_A, length: 0.2502964447764804, volume: 0.11019200579640138, height: 0.8232323232323232}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
