id: syn-1381
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19229851455184213, volume: 0.10623098293425055,
  height: 0.8303571428571428}
- {id: 1, label: BODY_LEGS, length: 0.15421607329803239, volume: 0.4458261674824712,
  height: 0.6076530612244898}
- {id: 2, label: HEAD, length: 0.07593070076573116, volume: 0.11588834501918242, height: 0.9131868131868133}
- {id: 3, label: ARM_A, length: 0.20226505574992798, volume: 0.09247254927900515,
  height: 0.6973214285714286}
- {id: 4, label: LEG_B, length: 0.18376744546880908, volume: 0.1259425849980156, height: 0.1926406926406926}
- {id: 5, label: LEG_A, length: 0.1915222101656573, volume: 0.113639370287075, height: 0.18487394957983197}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
