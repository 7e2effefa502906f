id: syn-1354
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2909448385456904, volume: 0.22524594352881053, height: 0.2720211988304093}
- {id: 1, label: BODY_ARM, length: 0.0966258669172268, volume: 0.2381499936118564,
  height: 0.690515350877193}
- {id: 2, label: LEG_A, length: 0.28924778114992705, volume: 0.2611473105915421, height: 0.3016050765210899}
- {id: 3, label: HEAD_UPARM, length: 0.0964217230034885, volume: 0.17324645458029897,
  height: 0.9007675438596491}
- {id: 4, label: ARM_A, length: 0.22675979038366723, volume: 0.10221029768749203,
  height: 0.7903766769865841}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
