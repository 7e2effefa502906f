id: syn-1486
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18863983626965425, volume: 0.12115359855800181,
  height: 0.8766603415559772}
- {id: 1, label: LEG_B, length: 0.2115674528581621, volume: 0.2547959315050856, height: 0.23105776444111026}
- {id: 2, label: LOWBODY, length: 0.052883869000478714, volume: 0.03965495043131197,
  height: 0.5112007168458781}
- {id: 3, label: LOWBODY, length: 0.01348351356462306, volume: 0.012231234710956614,
  height: 0.46953405017921146}
- {id: 4, label: BODY, length: 0.06272178244092594, volume: 0.14522981846272692, height: 0.6052227342549923}
- {id: 5, label: LEG_A, length: 0.2145587015199529, volume: 0.24204969743787824, height: 0.23105776444111026}
- {id: 6, label: HEAD, length: 0.06750500807654865, volume: 0.07415990730011589, height: 0.8456221198156681}
- {id: 7, label: ARM_A, length: 0.1886398362696543, volume: 0.11072486159392303, height: 0.8766603415559772}
edges:
- [0, 4]
- [0, 6]
- [0, 7]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
