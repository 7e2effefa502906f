id: syn-3047
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02468935092037294, volume: 0.0009208103130755065,
  height: 0.9934065934065934}
- {id: 1, label: ARM_B, length: 0.1777898996388478, volume: 0.10343769183548189, height: 0.8318978318978318}
- {id: 2, label: LEG_B, length: 0.25243469507418426, volume: 0.26611418047882135,
  height: 0.24989824989824982}
- {id: 3, label: BODY, length: 0.07212487583636884, volume: 0.1643646408839779, height: 0.6270200387847448}
- {id: 4, label: HEAD, length: 0.07737863979582196, volume: 0.1180939226519337, height: 0.8235294117647058}
- {id: 5, label: LEG_A, length: 0.21817364112362736, volume: 0.23549723756906077,
  height: 0.4268991877687529}
- {id: 6, label: ARM_A, length: 0.17740889761077683, volume: 0.11157151626764887,
  height: 0.6844093406593407}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
