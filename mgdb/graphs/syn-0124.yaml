id: syn-0124
topology: ARM_C+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: hand_on_belly_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
nodes:
- {id: 0, label: ARM_C, length: 0.21201431197006948, volume: 0.11028774901356944,
  height: 0.7364893171344782}
- {id: 1, label: LEG_B, length: 0.30005910823596993, volume: 0.2621499374458666, height: 0.26785714285714285}
- {id: 2, label: BODY_ARM, length: 0.09086292893314094, volume: 0.20113559811375228,
  height: 0.6753246753246753}
- {id: 3, label: HEAD_UPARM, length: 0.1016545362110309, volume: 0.18968337984794537,
  height: 0.8896103896103894}
- {id: 4, label: LEG_A, length: 0.29540911464978875, volume: 0.23674333557886634,
  height: 0.26785714285714285}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
