id: syn-3686
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.22042587641610037, volume: 0.10420178184444981,
  height: 0.8404901657913705}
- {id: 1, label: BODY_ARM, length: 0.07477366044796686, volume: 0.12424753190464725,
  height: 0.6752342704149932}
- {id: 2, label: HEAD_UPARM, length: 0.10652781799286157, volume: 0.19979532867806407,
  height: 0.8853413654618474}
- {id: 3, label: BODY_LEGS, length: 0.2887685440233655, volume: 0.3053214543703347,
  height: 0.28402498884426597}
- {id: 4, label: LEG_A, length: 0.015157700919742102, volume: 0.01161810739224657,
  height: 0.6024096385542169}
- {id: 5, label: LEG_B, length: 0.2084307242114233, volume: 0.18065254033228992, height: 0.45053899809765374}
- {id: 6, label: LOWARM_A, length: 0.08591567598854033, volume: 0.07416325547796775,
  height: 0.6771084337349399}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
