id: syn-3317
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15901801853277625, volume: 0.11147369034438553,
  height: 0.8051600340756966}
- {id: 1, label: LEG_B, length: 0.2522279509754783, volume: 0.23652467804906477, height: 0.2610441767068273}
- {id: 2, label: HEAD, length: 0.09166088980871423, volume: 0.12254530621758639, height: 0.9025575988163179}
- {id: 3, label: BODY, length: 0.07105541252439443, volume: 0.17522288910902628, height: 0.662178124261753}
- {id: 4, label: UNLABELED, length: 0.014460104628557555, volume: 0.008449391061126974,
  height: 0.7724230254350736}
- {id: 5, label: LEG_A, length: 0.24573799180984426, volume: 0.242701474273061, height: 0.26750137806126467}
- {id: 6, label: ARM_A, length: 0.1658396317202349, volume: 0.10308257094574909, height: 0.6832491255343954}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
