id: syn-3001
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 2
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.19258623765948849, volume: 0.08599136298204407,
  height: 0.7200367164961972}
- {id: 1, label: LEG_B, length: 0.2942738396720596, volume: 0.24873096446700504, height: 0.2807366849178696}
- {id: 2, label: LEG_A, length: 0.2967369091259757, volume: 0.23130540192438817, height: 0.29268292682926833}
- {id: 3, label: BODY_ARM, length: 0.12662882689547986, volume: 0.2829002197136146,
  height: 0.6953155245838172}
- {id: 4, label: HEAD_UPARM, length: 0.08977418664699638, volume: 0.15107205091294795,
  height: 0.9140921409214093}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
