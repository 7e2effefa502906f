id: syn-0095
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 0
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.16872077080243153, volume: 0.1379619931168637, height: 0.7440895372233399}
- {id: 1, label: LEG_B, length: 0.21979172594333038, volume: 0.1891366152925333, height: 0.3108417949557811}
- {id: 2, label: LOWBODY, length: 0.016054624245996418, volume: 0.014364806224749366,
  height: 0.619718309859155}
- {id: 3, label: HEAD, length: 0.08097563629238295, volume: 0.1167140505760886, height: 0.9167505030181086}
- {id: 4, label: BODY, length: 0.06939829713656864, volume: 0.14469549603471496, height: 0.7256455399061034}
- {id: 5, label: BODY_ARM, length: 0.20807727458549008, volume: 0.17596887625317972,
  height: 0.791177621283255}
- {id: 6, label: LEG_A, length: 0.23698167099380002, volume: 0.22115816250187043,
  height: 0.3043478260869565}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
