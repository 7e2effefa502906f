id: syn-2322
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.27171171734749683, volume: 0.2487019339303183,
  height: 0.8974931744849838}
- {id: 1, label: LEG_B, length: 0.24086324891538868, volume: 0.24162841447813982,
  height: 0.39853325296363273}
- {id: 2, label: BODY, length: 0.07286214505215874, volume: 0.16863571374821282, height: 0.6576652601969057}
- {id: 3, label: UNLABELED, length: 0.013242635505426691, volume: 0.006622018210550079,
  height: 0.7594936708860759}
- {id: 4, label: LEG_A, length: 0.23030503204000638, volume: 0.23590939875084657,
  height: 0.2667205314660202}
- {id: 5, label: ARM_A, length: 0.17101522113952286, volume: 0.09850252088193243,
  height: 0.8339087073264289}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
