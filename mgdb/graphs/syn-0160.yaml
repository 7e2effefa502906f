id: syn-0160
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18167738695908026, volume: 0.10445660672400313,
  height: 0.7899305555555556}
- {id: 1, label: LEG_B, length: 0.23131460324611805, volume: 0.21704456606724004,
  height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.08721324192823021, volume: 0.21626270523846758, height: 0.6535947712418301}
- {id: 3, label: HEAD, length: 0.07576008688040745, volume: 0.11274433150899141, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.2423572940270837, volume: 0.24863174354964818, height: 0.25966183574879215}
- {id: 5, label: ARM_A, length: 0.1816773869590803, volume: 0.10086004691164972, height: 0.7899305555555556}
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
