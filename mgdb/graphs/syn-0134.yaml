id: syn-0134
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19112232040042532, volume: 0.09674969623329283,
  height: 0.536231884057971}
- {id: 1, label: LEG_B, length: 0.2373805872414852, volume: 0.2680741190765492, height: 0.20175438596491221}
- {id: 2, label: HEAD, length: 0.08211966322496252, volume: 0.11011543134872419, height: 0.7236714975845412}
- {id: 3, label: BODY, length: 0.07098908853542422, volume: 0.1830194410692588, height: 0.493719806763285}
- {id: 4, label: LEG_A, length: 0.23010988549230144, volume: 0.24711421628189548,
  height: 0.20175438596491221}
- {id: 5, label: ARM_A, length: 0.18827845510540142, volume: 0.09492709599027946,
  height: 0.8043478260869565}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
