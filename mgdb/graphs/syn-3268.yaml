id: syn-3268
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.1908014897119593, volume: 0.1013845466726217, height: 0.8240766073871408}
- {id: 1, label: LEG_B, length: 0.23356925594259625, volume: 0.24616644335268723,
  height: 0.26104328523862375}
- {id: 2, label: BODY, length: 0.08305372254259354, volume: 0.1930177162423701, height: 0.6594427244582044}
- {id: 3, label: HEAD_UPARM, length: 0.25900627586025454, volume: 0.22353729343456902,
  height: 0.8975113122171946}
- {id: 4, label: LEG_A, length: 0.23356925594259625, volume: 0.23589400029775198,
  height: 0.2608213096559378}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
