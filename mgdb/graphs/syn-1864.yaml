id: syn-1864
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1135023104365709, volume: 0.09209783631232361, height: 0.7178932178932179}
- {id: 1, label: LEG_B, length: 0.284703714662184, volume: 0.23236124176857947, height: 0.4050135910601026}
- {id: 2, label: BODY, length: 0.07182780187347976, volume: 0.11467544684854186, height: 0.6569264069264068}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11300088074067198, volume: 0.23057384760112887,
  height: 0.8759740259740258}
- {id: 4, label: LEG_A, length: 0.3034629818505224, volume: 0.24487300094073375, height: 0.2638146167557932}
- {id: 5, label: ARM_A, length: 0.1135023104365709, volume: 0.08541862652869238, height: 0.7178932178932179}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
