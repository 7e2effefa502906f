id: syn-2489
topology: ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.2055023111515129, volume: 0.10997705514676795, height: 0.8399646330680814}
- {id: 1, label: LEG_B, length: 0.3059792290328609, volume: 0.2615713268454783, height: 0.2764423076923077}
- {id: 2, label: LOWARM_A, length: 0.09389386080570028, volume: 0.17264024052535804,
  height: 0.6730769230769231}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.12353378180531999, volume: 0.21125089010206505,
  height: 0.8846153846153845}
- {id: 4, label: LEG_A, length: 0.2710908172046059, volume: 0.24456048738033073, height: 0.4679487179487179}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
