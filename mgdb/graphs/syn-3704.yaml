id: syn-3704
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r+hand_on_belly_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_A, length: 0.11942752619368328, volume: 0.09679003252930707,
  height: 0.833115468409586}
- {id: 1, label: UNLABELED, length: 0.035486198421444515, volume: 0.0032529307064383477,
  height: 0.9235294117647059}
- {id: 2, label: HEAD_UPARM, length: 0.2138417158665869, volume: 0.22905542257411157,
  height: 0.9156332803391628}
- {id: 3, label: LEG_B, length: 0.2645199245781645, volume: 0.24642484502547105, height: 0.38832649338805286}
- {id: 4, label: LOWARM_A, length: 0.0930235697679687, volume: 0.18928374148407293,
  height: 0.6470588235294118}
- {id: 5, label: LEG_A, length: 0.2737010651721519, volume: 0.23519302768059905, height: 0.2544313725490196}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
