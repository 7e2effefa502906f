id: syn-1902
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17749523699595438, volume: 0.1249231309848019, height: 0.5887002341920375}
- {id: 1, label: LEG_B, length: 0.15056799221231207, volume: 0.0795045242906088, height: 0.1693989071038251}
- {id: 2, label: LEG_A, length: 0.08801603246803422, volume: 0.16884828252657472,
  height: 0.40671350507416076}
- {id: 3, label: BODY, length: 0.07099954750246176, volume: 0.16840903101115698, height: 0.5993364558938329}
- {id: 4, label: LEG_A, length: 0.23759438526440982, volume: 0.25713783712553806,
  height: 0.2468123861566485}
- {id: 5, label: HEAD, length: 0.08600957008629, volume: 0.11367829219010805, height: 0.8755122950819674}
- {id: 6, label: ARM_A, length: 0.1893172354705378, volume: 0.08749890187121145, height: 0.6549180327868853}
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
