id: syn-2607
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.07064847969642744, volume: 0.1736478243188288,
  height: 0.661281179138322}
- {id: 1, label: LEG_B, length: 0.2894063797838259, volume: 0.24298495323302155, height: 0.26580086580086576}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.12761539991271442, volume: 0.2163481089873933,
  height: 0.8802622498274675}
- {id: 3, label: LEG_A, length: 0.28962810561127766, volume: 0.25579503863359093,
  height: 0.28196649029982357}
- {id: 4, label: ARM_A, length: 0.22270163499575465, volume: 0.11122407482716552,
  height: 0.7755847953216376}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
