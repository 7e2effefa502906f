id: syn-0541
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23325023853200663, volume: 0.10394620811287478,
  height: 0.8500209467951404}
- {id: 1, label: BODY_LEGS, length: 0.401047105479023, volume: 0.675595238095238,
  height: 0.35152982610609723}
- {id: 2, label: HEAD, length: 0.11449342984373624, volume: 0.11948853615520282, height: 0.8498376623376622}
- {id: 3, label: ARM_A, length: 0.2512092261452341, volume: 0.1009700176366843, height: 0.6948051948051946}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
