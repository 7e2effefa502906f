id: syn-2245
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.26502947645924485, volume: 0.11246886674968867,
  height: 0.8554033485540334}
- {id: 1, label: BODY_LEGS, length: 0.36643698906691924, volume: 0.6450809464508095,
  height: 0.35863462834044474}
- {id: 2, label: HEAD, length: 0.10803252939936049, volume: 0.13511830635118308, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.2605010050744755, volume: 0.1073318804483188, height: 0.8538812785388128}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
