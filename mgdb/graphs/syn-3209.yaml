id: syn-3209
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.025658181511910204, volume: 0.002631578947368421,
  height: 0.7478632478632478}
- {id: 1, label: UNLABELED, length: 0.01473268962035054, volume: 0.0010835913312693497,
  height: 0.7371794871794871}
- {id: 2, label: ARM_B, length: 0.1517517196027151, volume: 0.10046439628482971, height: 0.8172161172161171}
- {id: 3, label: LEG_B, length: 0.2106132398063419, volume: 0.23328173374613004, height: 0.28232405891980356}
- {id: 4, label: BODY, length: 0.06889274813098283, volume: 0.18343653250773995, height: 0.6675213675213675}
- {id: 5, label: HEAD, length: 0.07964500235021807, volume: 0.1264705882352941, height: 0.8903133903133903}
- {id: 6, label: LEG_A, length: 0.22095727723030392, volume: 0.2546439628482972, height: 0.2835595776772246}
- {id: 7, label: ARM_A, length: 0.1628338054712461, volume: 0.09512383900928793, height: 0.8545787545787543}
- {id: 8, label: UNLABELED, length: 0.01439802013678182, volume: 0.0006191950464396284,
  height: 0.8525641025641024}
- {id: 9, label: UNLABELED, length: 0.01414196141699561, volume: 0.0003095975232198142,
  height: 0.8541666666666665}
- {id: 10, label: UNLABELED, length: 0.01066943317177344, volume: 0.0005417956656346748,
  height: 0.8568376068376067}
- {id: 11, label: UNLABELED, length: 0.02570592155038039, volume: 0.0013931888544891642,
  height: 0.8435897435897435}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 10]
- [8, 10]
- [9, 10]
- [9, 11]
- [10, 11]
