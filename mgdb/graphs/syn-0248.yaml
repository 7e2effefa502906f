id: syn-0248
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+legs_together+rest+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: legs_together
  left_arm_pose: rest
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2444256832992164, volume: 0.09893569180032978, height: 0.8207091055600321}
- {id: 1, label: BODY_LEGS, length: 0.4346317023324101, volume: 0.715484934792385,
  height: 0.36544410075121514}
- {id: 2, label: HEAD, length: 0.10910276305070414, volume: 0.1008844251236696, height: 0.9031963470319636}
- {id: 3, label: ARM_A, length: 0.2118398513176693, volume: 0.08469494828361564, height: 0.7552114353782011}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
