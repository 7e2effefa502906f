id: syn-2826
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_r+knee_raised_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_r
  left_arm_pose: knee_raised_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1672119123458224, volume: 0.08969195602481768, height: 0.8850088183421516}
- {id: 1, label: LEG_B, length: 0.24805167626999275, volume: 0.26352454555349947,
  height: 0.2816555872111427}
- {id: 2, label: BODY, length: 0.07519356131304847, volume: 0.1933166430826167, height: 0.6977880658436214}
- {id: 3, label: HEAD, length: 0.10183690080533209, volume: 0.11069990203548491, height: 0.9219977553310887}
- {id: 4, label: LEG_A, length: 0.24172492039773097, volume: 0.2528572983563731, height: 0.29638028050726467}
- {id: 5, label: ARM_A, length: 0.16598102886807348, volume: 0.089909654947208, height: 0.8380952380952382}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
