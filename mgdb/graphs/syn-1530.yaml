id: syn-1530
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r+rest+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
  left_arm_pose: rest
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: LEG_B, length: 0.2340938185110436, volume: 0.23676843087588323, height: 0.3893459915611814}
- {id: 1, label: HEAD_UPARM, length: 0.26622149895866476, volume: 0.2110385281962405,
  height: 0.8910291689598238}
- {id: 2, label: BODY, length: 0.08119217376950846, volume: 0.19530729236101854, height: 0.6711342764954084}
- {id: 3, label: LEG_A, length: 0.25750650303243316, volume: 0.2566324490067991, height: 0.25071729957805905}
- {id: 4, label: ARM_A, length: 0.16098600572835006, volume: 0.10025329956005867,
  height: 0.7417721518987341}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
