id: syn-2315
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1727223984721462, volume: 0.13011644934105013, height: 0.5876418663303908}
- {id: 1, label: LEG_B, length: 0.1437197435739777, volume: 0.08939404504567323, height: 0.19672131147540986}
- {id: 2, label: LEG_A, length: 0.08073294192801919, volume: 0.1539641587058085, height: 0.42875157629255983}
- {id: 3, label: BODY, length: 0.06077885769306847, volume: 0.11080119935848268, height: 0.5833333333333335}
- {id: 4, label: LEG_A, length: 0.23406281667467654, volume: 0.2691583571577993, height: 0.27825711820534943}
- {id: 5, label: HEAD, length: 0.10727154379902569, volume: 0.1390419078167492, height: 0.8515962036238136}
- {id: 6, label: ARM_A, length: 0.20071169785908627, volume: 0.10752388257443692,
  height: 0.7999035679845711}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
