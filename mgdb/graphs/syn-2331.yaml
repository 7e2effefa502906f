id: syn-2331
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.27547628300922533, volume: 0.2498869630746043,
  height: 0.8974931744849838}
- {id: 1, label: LEG_B, length: 0.24420040906766727, volume: 0.24265259984928408,
  height: 0.39853325296363273}
- {id: 2, label: BODY, length: 0.07387165002301886, volume: 0.16940467219291633, height: 0.6576652601969057}
- {id: 3, label: UNLABELED, length: 0.013426112211478197, volume: 0.006706857573474,
  height: 0.7594936708860759}
- {id: 4, label: LEG_A, length: 0.2334959081045534, volume: 0.23639788997739258, height: 0.2667205314660202}
- {id: 5, label: ARM_A, length: 0.159529637584057, volume: 0.09495101733232855, height: 0.7301084990958409}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
