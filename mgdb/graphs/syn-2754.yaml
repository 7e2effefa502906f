id: syn-2754
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l+a_pose+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
  left_arm_pose: a_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.016236209771971967, volume: 0.0007526072465326309,
  height: 0.6320987654320986}
- {id: 1, label: UNLABELED, length: 0.02660454843907278, volume: 0.0009676378883990968,
  height: 0.6438271604938272}
- {id: 2, label: ARM_B, length: 0.16057809484114466, volume: 0.09278572196538007,
  height: 0.7653406492912666}
- {id: 3, label: LEG_B, length: 0.24493003537176689, volume: 0.25201591226749814,
  height: 0.29638028050726467}
- {id: 4, label: HEAD, length: 0.07581652908884418, volume: 0.11364369422642727, height: 0.9005083514887436}
- {id: 5, label: BODY, length: 0.06988848209176275, volume: 0.17374475862810448, height: 0.6916323731138547}
- {id: 6, label: ARM_A, length: 0.15460542049007406, volume: 0.10762283625416622,
  height: 0.7713920817369093}
- {id: 7, label: LEG_A, length: 0.2513406799053628, volume: 0.2584668315234921, height: 0.2816555872111427}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
