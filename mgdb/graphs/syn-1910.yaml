id: syn-1910
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17202784307873348, volume: 0.11677675033025099,
  height: 0.5884074941451992}
- {id: 1, label: LEG_B, length: 0.14799024212264628, volume: 0.07970057243505065,
  height: 0.1693989071038251}
- {id: 2, label: LEG_A, length: 0.08650918275679823, volume: 0.16926464112725673,
  height: 0.40671350507416076}
- {id: 3, label: HEAD, length: 0.08899228497608579, volume: 0.11756935270805814, height: 0.8678881388621025}
- {id: 4, label: BODY, length: 0.06735537822354101, volume: 0.16195508586525761, height: 0.5987509758001561}
- {id: 5, label: LEG_A, length: 0.23352672826161328, volume: 0.25750770585645094,
  height: 0.2468123861566485}
- {id: 6, label: ARM_A, length: 0.1794111175601331, volume: 0.09678555702333774, height: 0.6719359875097579}
- {id: 7, label: UNLABELED, length: 0.024187223020448848, volume: 0.00044033465433729644,
  height: 0.5095628415300546}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
