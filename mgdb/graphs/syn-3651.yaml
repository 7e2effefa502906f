id: syn-3651
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.15210056589455168, volume: 0.11284139913751796,
  height: 0.6711111111111111}
- {id: 1, label: LEG_B, length: 0.2380369664444597, volume: 0.23957834211787257, height: 0.2565925925925926}
- {id: 2, label: BODY, length: 0.07415010470071369, volume: 0.1749520843315764, height: 0.6274509803921569}
- {id: 3, label: HEAD, length: 0.09707752828767559, volume: 0.1264973646382367, height: 0.8792982456140349}
- {id: 4, label: LEG_A, length: 0.22839539603277342, volume: 0.24005749880210828,
  height: 0.2763888888888889}
- {id: 5, label: ARM_A, length: 0.1745424128110671, volume: 0.10463584091998084, height: 0.8563809523809524}
- {id: 6, label: UNLABELED, length: 0.01311561934673697, volume: 0.0005390512697652132,
  height: 0.9066666666666666}
- {id: 7, label: UNLABELED, length: 0.02258140648202184, volume: 0.000898418782942022,
  height: 0.8879999999999999}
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
- [5, 6]
- [5, 7]
- [6, 7]
