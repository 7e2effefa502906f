id: syn-0108
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 1
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.08177842615907922, volume: 0.20506523407521102, height: 0.7388059701492536}
- {id: 1, label: ARM_A, length: 0.17915498355496756, volume: 0.1094397544128933, height: 0.821961620469083}
- {id: 2, label: LEG_B, length: 0.26820208508037147, volume: 0.24297774366845737,
  height: 0.28898062877103825}
- {id: 3, label: HEAD_UPARM, length: 0.21790286838397194, volume: 0.20813507290867228,
  height: 0.945415778251599}
- {id: 4, label: LEG_A, length: 0.2529616368216098, volume: 0.23438219493476592, height: 0.3066485753052916}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
