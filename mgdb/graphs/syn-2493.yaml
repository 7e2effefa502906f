id: syn-2493
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+t_pose+hand_on_belly_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: t_pose
  left_arm_pose: hand_on_belly_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.03154196714018447, volume: 0.0014662756598240471,
  height: 0.9588744588744588}
- {id: 1, label: ARM_A, length: 0.1966972240488843, volume: 0.10811853681123632, height: 0.8926127635805056}
- {id: 2, label: UNLABELED, length: 0.02474260310393742, volume: 0.0008488964346349746,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.27589540802557394, volume: 0.252430930699182, height: 0.2683982683982684}
- {id: 4, label: BODY_ARM, length: 0.0821597722771406, volume: 0.1876061120543294,
  height: 0.6629148629148629}
- {id: 5, label: HEAD_BODY_ARMS, length: 0.11306761737870531, volume: 0.21770334928229668,
  height: 0.8887445887445886}
- {id: 6, label: LEG_A, length: 0.27589540802557394, volume: 0.2318258990584967, height: 0.2683982683982684}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
