id: syn-2031
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l+arm_on_body_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.2350172414948262, volume: 0.18012304779933744, height: 0.6993464052287582}
- {id: 1, label: LEG_B, length: 0.26443411914167725, volume: 0.18977756743965926,
  height: 0.23696271522358484}
- {id: 2, label: BODY, length: 0.02460727581386446, volume: 0.02905821107430194, height: 0.5024154589371981}
- {id: 3, label: BODY_ARM, length: 0.10567321433563051, volume: 0.21476573592049217,
  height: 0.6449275362318841}
- {id: 4, label: HEAD_UPARM, length: 0.09902575852551564, volume: 0.1615712257453857,
  height: 0.8840579710144928}
- {id: 5, label: LEG_A, length: 0.27124239068848593, volume: 0.22470421202082347,
  height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
