id: syn-3177
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.021677597428437317, volume: 0.0005654109831083469,
  height: 0.9907407407407408}
- {id: 1, label: UNLABELED, length: 0.017630568739210765, volume: 0.0018375856951021274,
  height: 0.9583333333333331}
- {id: 2, label: UNLABELED, length: 0.016123721830788515, volume: 0.000989469220439607,
  height: 0.9386574074074073}
- {id: 3, label: ARM_B, length: 0.1663923893235534, volume: 0.10071383136617429, height: 0.7631874298540965}
- {id: 4, label: LEG_A, length: 0.22041338490374623, volume: 0.26334016538271254,
  height: 0.22577519379844954}
- {id: 5, label: BODY, length: 0.05927458465684133, volume: 0.141776804014418, height: 0.5277777777777777}
- {id: 6, label: UNLABELED, length: 0.012234987203137619, volume: 0.006926284543077249,
  height: 0.6388888888888888}
- {id: 7, label: LEG_A, length: 0.08470134517988549, volume: 0.1704714114071666, height: 0.36718750000000006}
- {id: 8, label: ARM_A, length: 0.1689162695022067, volume: 0.11244610926567249, height: 0.5295698924731183}
- {id: 9, label: HEAD, length: 0.08573010760825235, volume: 0.12092727401229769, height: 0.7777777777777777}
- {id: 10, label: LEG_B, length: 0.14690504362394038, volume: 0.08000565410983108,
  height: 0.14415708812260533}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 8]
- [6, 9]
- [7, 8]
- [7, 10]
- [8, 9]
- [8, 10]
