id: syn-2496
topology: HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r+hand_on_belly_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.33078202090700015, volume: 0.3124133682427229,
  height: 0.8977413750310249}
- {id: 1, label: LEG_B, length: 0.29498727804088654, volume: 0.25019251501617124,
  height: 0.39853325296363273}
- {id: 2, label: LOWARM_A, length: 0.09255361636760664, volume: 0.1966733405205606,
  height: 0.6640295358649789}
- {id: 3, label: LEG_A, length: 0.28167708468450675, volume: 0.24072077622054516,
  height: 0.2667205314660202}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
