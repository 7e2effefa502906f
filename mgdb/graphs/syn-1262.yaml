id: syn-1262
topology: ARM+BODY_ARM+HEAD+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2597083405370637, volume: 0.2752411026713322, height: 0.23774622079706828}
- {id: 1, label: BODY_ARM, length: 0.07645282311480077, volume: 0.18272595374242556,
  height: 0.5851493139628732}
- {id: 2, label: LOWARM_A, length: 0.1136741899984297, volume: 0.05061022446018606,
  height: 0.9585687382297553}
- {id: 3, label: HEAD_UPARM, length: 0.0925208698505028, volume: 0.114619783220961,
  height: 0.8297551789077212}
- {id: 4, label: LEG_A, length: 0.2592052826201863, volume: 0.26346334385934966, height: 0.23728813559322037}
- {id: 5, label: HEAD, length: 0.09229223022636271, volume: 0.028420244089784077,
  height: 0.9055690072639226}
- {id: 6, label: ARM_A, length: 0.10614626365265406, volume: 0.08491934795596143,
  height: 0.782297551789077}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [5, 6]
