id: syn-3131
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.190078010969714, volume: 0.11822110692876063, height: 0.5923076923076923}
- {id: 1, label: LEG_B, length: 0.15431716024020803, volume: 0.08260142199916354,
  height: 0.1713527851458886}
- {id: 2, label: LEG_A, length: 0.08714042052472863, volume: 0.16966401784469537,
  height: 0.4092307692307692}
- {id: 3, label: BODY, length: 0.07671771841612046, volume: 0.1700822528927924, height: 0.5932692307692308}
- {id: 4, label: HEAD, length: 0.08819334954780135, volume: 0.11445699149588735, height: 0.8683760683760683}
- {id: 5, label: LEG_A, length: 0.2478213466034004, volume: 0.2549142618151401, height: 0.24405594405594394}
- {id: 6, label: ARM_A, length: 0.15573199369802712, volume: 0.09005994702356057,
  height: 0.6846153846153846}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
