id: syn-0143
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2651055965152579, volume: 0.10184909036683566, height: 0.8263888888888888}
- {id: 1, label: BODY_LEGS, length: 0.4154666382887046, volume: 0.7090665076051296,
  height: 0.3334677419354838}
- {id: 2, label: HEAD, length: 0.10443625193881274, volume: 0.10169997017596182, height: 0.8241666666666667}
- {id: 3, label: ARM_A, length: 0.21499151325722465, volume: 0.08738443185207277,
  height: 0.677403846153846}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
