id: syn-2407
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.26417536951682336, volume: 0.2496039828015388,
  height: 0.8974931744849838}
- {id: 1, label: LEG_B, length: 0.23418253142122583, volume: 0.24289054838953006,
  height: 0.39853325296363273}
- {id: 2, label: BODY, length: 0.07084119993369783, volume: 0.1695707927887154, height: 0.6576652601969057}
- {id: 3, label: UNLABELED, length: 0.012875330376527576, volume: 0.006713434412008749,
  height: 0.7594936708860759}
- {id: 4, label: LEG_A, length: 0.22391716314148505, volume: 0.23647884136682507,
  height: 0.2667205314660202}
- {id: 5, label: ARM_A, length: 0.14550282600360265, volume: 0.09097080787508485,
  height: 0.7543366150961086}
- {id: 6, label: UNLABELED, length: 0.01866265931572139, volume: 0.0015086369465188202,
  height: 0.6139240506329113}
- {id: 7, label: UNLABELED, length: 0.02984292029091625, volume: 0.00226295541977823,
  height: 0.60126582278481}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
