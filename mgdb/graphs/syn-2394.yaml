id: syn-2394
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.19917722549675632, volume: 0.10329408257564465,
  height: 0.8008040935672512}
- {id: 1, label: BODY, length: 0.0798353748346406, volume: 0.17908779251751375, height: 0.665296052631579}
- {id: 2, label: HEAD, length: 0.08773330657530262, volume: 0.13340289163809807, height: 0.8939628482972135}
- {id: 3, label: LEG_B, length: 0.25396168324744656, volume: 0.25346549411238634,
  height: 0.2888888888888888}
- {id: 4, label: ARM_A, length: 0.12920457289168782, volume: 0.11149202563720374,
  height: 0.7155388471177946}
- {id: 5, label: LEG_A, length: 0.25008783695416603, volume: 0.21925771351915338,
  height: 0.2673572228443448}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
