id: syn-1178
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.17154435791877037, volume: 0.10804267909979376,
  height: 0.7671428571428571}
- {id: 1, label: LEG_B, length: 0.24765374879746935, volume: 0.24934995068591406,
  height: 0.2677018633540372}
- {id: 2, label: BODY, length: 0.07362110024342408, volume: 0.1740338922263068, height: 0.679591836734694}
- {id: 3, label: HEAD, length: 0.08339095877799484, volume: 0.14014166591948352, height: 0.8990476190476191}
- {id: 4, label: LEG_A, length: 0.24404478198372268, volume: 0.23751457007083293,
  height: 0.2677018633540372}
- {id: 5, label: ARM_A, length: 0.17974505227861856, volume: 0.09091724199766878,
  height: 0.8562770562770564}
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
