id: syn-1124
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r+arm_raised_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
  left_arm_pose: arm_raised_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.019983367815857085, volume: 0.0034779584383966607,
  height: 0.4482758620689655}
- {id: 1, label: ARM_B, length: 0.1508888119916342, volume: 0.10929484392661507, height: 0.5989272030651341}
- {id: 2, label: UNLABELED, length: 0.020645514008288644, volume: 0.0006086427267194155,
  height: 0.4540229885057471}
- {id: 3, label: LEG_B, length: 0.22297477013887632, volume: 0.23180592991913743,
  height: 0.3490847169008089}
- {id: 4, label: LOWBODY, length: 0.0746969080671581, volume: 0.1832014607425441,
  height: 0.5747126436781609}
- {id: 5, label: LEG_A, length: 0.24414677018529357, volume: 0.24928267107208066,
  height: 0.23124733929331617}
- {id: 6, label: BODY, length: 0.018331064086815434, volume: 0.01669420050430397,
  height: 0.6781609195402298}
- {id: 7, label: HEAD, length: 0.07723031320004733, volume: 0.11781584210068688, height: 0.7753147235905855}
- {id: 8, label: ARM_A, length: 0.17110248050602936, volume: 0.08781845056951569,
  height: 0.8449644225506294}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
