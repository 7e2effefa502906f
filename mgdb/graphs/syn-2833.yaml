id: syn-2833
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15872367738931492, volume: 0.0887728459530026, height: 0.749367088607595}
- {id: 1, label: BODY, length: 0.014716548147767544, volume: 0.014577893820713663,
  height: 0.8037974683544303}
- {id: 2, label: HEAD, length: 0.06814647636609755, volume: 0.1098781549173194, height: 0.9113924050632911}
- {id: 3, label: LEG_B, length: 0.24403304910593787, volume: 0.25489556135770236,
  height: 0.28821811100292105}
- {id: 4, label: LOWBODY, length: 0.06880600582747944, volume: 0.1814621409921671,
  height: 0.689873417721519}
- {id: 5, label: ARM_A, length: 0.18299649748795244, volume: 0.09301566579634464,
  height: 0.8547634910059958}
- {id: 6, label: LEG_A, length: 0.2383891431098857, volume: 0.2558746736292428, height: 0.3032808059932834}
- {id: 7, label: UNLABELED, length: 0.024188602565564578, volume: 0.0015230635335073976,
  height: 0.8556962025316455}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
