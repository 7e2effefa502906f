id: syn-0427
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16274953370667913, volume: 0.08550991654925762,
  height: 0.6614779030237967}
- {id: 1, label: HEAD, length: 0.07806938606025908, volume: 0.11336295654058742, height: 0.9051069703243618}
- {id: 2, label: LEG_B, length: 0.24437533340578088, volume: 0.24428308225858894,
  height: 0.257188865884518}
- {id: 3, label: BODY, length: 0.014548523656045339, volume: 0.013547198439362742,
  height: 0.784219001610306}
- {id: 4, label: LOWBODY, length: 0.07342040426215796, volume: 0.18868537986344427,
  height: 0.6660225442834138}
- {id: 5, label: ARM_A, length: 0.1858638175859053, volume: 0.10664354611466348, height: 0.7540760869565217}
- {id: 6, label: LEG_A, length: 0.24097300132317237, volume: 0.2479679202340956, height: 0.2747872095698182}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
