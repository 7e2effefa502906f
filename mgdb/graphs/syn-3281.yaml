id: syn-3281
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.021594936917671427, volume: 0.0005729838132072769,
  height: 0.9907407407407408}
- {id: 1, label: UNLABELED, length: 0.01756334026419699, volume: 0.00186219739292365,
  height: 0.9583333333333331}
- {id: 2, label: UNLABELED, length: 0.016062239229389538, volume: 0.0010027216731127344,
  height: 0.9386574074074073}
- {id: 3, label: ARM_B, length: 0.16647914929508492, volume: 0.09540180489901161,
  height: 0.7631874298540964}
- {id: 4, label: LEG_B, length: 0.21957290970644042, volume: 0.263071193238791, height: 0.22577519379844954}
- {id: 5, label: BODY, length: 0.05902309812754841, volume: 0.1488325454805902, height: 0.5287037037037037}
- {id: 6, label: HEAD, length: 0.08414646982041081, volume: 0.11495487752470993, height: 0.7770467836257309}
- {id: 7, label: LOWBODY, length: 0.018898135387984873, volume: 0.020699040252112878,
  height: 0.412037037037037}
- {id: 8, label: ARM_A, length: 0.18776364107415278, volume: 0.15270018621973927,
  height: 0.588991769547325}
- {id: 9, label: LEG_A, length: 0.20889608017711986, volume: 0.20090244950580147,
  height: 0.20127314814814815}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 9]
