id: syn-3126
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+t_pose+a_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: t_pose
  left_arm_pose: a_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.026778095761064304, volume: 0.0012051822838204278,
  height: 0.9618473895582331}
- {id: 1, label: ARM_B, length: 0.17018135293829173, volume: 0.095811991563724, height: 0.8897407813070465}
- {id: 2, label: UNLABELED, length: 0.019394463935584732, volume: 0.0007532389273877674,
  height: 0.9734939759036144}
- {id: 3, label: LEG_B, length: 0.23204623085750578, volume: 0.24841819825248568,
  height: 0.2673334848829279}
- {id: 4, label: BODY, length: 0.07938287693831562, volume: 0.19795119011750528, height: 0.6753329105897274}
- {id: 5, label: HEAD, length: 0.07789433687210413, volume: 0.1146429647484182, height: 0.9082998661311914}
- {id: 6, label: LEG_A, length: 0.23204623085750578, volume: 0.23885206387466104,
  height: 0.26710616049102065}
- {id: 7, label: ARM_A, length: 0.16227641183962788, volume: 0.10236517023199758,
  height: 0.7450446949086669}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
