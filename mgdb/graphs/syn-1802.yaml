id: syn-1802
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.171279519820736, volume: 0.10080030487804878, height: 0.8606811145510836}
- {id: 1, label: LEG_B, length: 0.22064540914861533, volume: 0.23713795731707316,
  height: 0.4058061821219715}
- {id: 2, label: BODY, length: 0.07633065584653115, volume: 0.19359756097560976, height: 0.691063596491228}
- {id: 3, label: HEAD, length: 0.13020486647950744, volume: 0.12204649390243903, height: 0.9351179673321234}
- {id: 4, label: LEG_A, length: 0.23604310171840434, volume: 0.24761814024390244,
  height: 0.2608771929824562}
- {id: 5, label: ARM_A, length: 0.16549644698620575, volume: 0.09879954268292683,
  height: 0.8606811145510836}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
