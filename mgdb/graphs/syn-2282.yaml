id: syn-2282
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.20166376513780787, volume: 0.10058219702773095,
  height: 0.7368421052631579}
- {id: 1, label: BODY_ARM, length: 0.10501613754197636, volume: 0.23180634288340737,
  height: 0.6776315789473685}
- {id: 2, label: HEAD_UPARM, length: 0.09827676400569407, volume: 0.17856595679485213,
  height: 0.894736842105263}
- {id: 3, label: LEG_B, length: 0.29645197269700246, volume: 0.2524130534702007, height: 0.28289473684210525}
- {id: 4, label: LEG_A, length: 0.2985913606175193, volume: 0.2366324498238088, height: 0.2673572228443448}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
