id: syn-1984
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03310445032661294, volume: 0.004653813277614208,
  height: 0.5210210210210209}
- {id: 1, label: ARM_B, length: 0.12437347663717295, volume: 0.1081774147592364, height: 0.7016789516789516}
- {id: 2, label: LEG_B, length: 0.045331387042195796, volume: 0.01624085858106183,
  height: 0.5377252252252251}
- {id: 3, label: LEG_A, length: 0.17080088717663877, volume: 0.10798746319688479,
  height: 0.38001638001638005}
- {id: 4, label: LEG_B, length: 0.04344628026719391, volume: 0.09450090226992118,
  height: 0.5506756756756757}
- {id: 5, label: BODY, length: 0.06935343807841308, volume: 0.16031911862475068, height: 0.6767151767151767}
- {id: 6, label: LEG_A, length: 0.24882608125788686, volume: 0.2795137240003799, height: 0.27988565488565487}
- {id: 7, label: HEAD, length: 0.08204754124519609, volume: 0.13391585145787824, height: 0.8910969793322733}
- {id: 8, label: ARM_A, length: 0.18271645796868963, volume: 0.09469085383227278,
  height: 0.8558558558558557}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 7]
- [1, 8]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
