id: syn-3653
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose+lunge_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02878365909582216, volume: 0.0007211971873309693,
  height: 0.8072289156626509}
- {id: 1, label: ARM_B, length: 0.14522265772566126, volume: 0.09393593364985875,
  height: 0.8247364457831327}
- {id: 2, label: BODY, length: 0.05197797067415315, volume: 0.03263417272672636, height: 0.768574297188755}
- {id: 3, label: LEG_B, length: 0.2157685251743899, volume: 0.24719033595768972, height: 0.26756080927483517}
- {id: 4, label: LOWBODY, length: 0.06524710444143496, volume: 0.15740128613498405,
  height: 0.6637136782423814}
- {id: 5, label: HEAD, length: 0.07937619744591029, volume: 0.1323997836408438, height: 0.8965863453815262}
- {id: 6, label: LEG_A, length: 0.21543399958568732, volume: 0.2380551715848308, height: 0.26756080927483517}
- {id: 7, label: ARM_A, length: 0.16545237508226676, volume: 0.09633992427429532,
  height: 0.874756167527252}
- {id: 8, label: UNLABELED, length: 0.016395832651006522, volume: 0.0007211971873309693,
  height: 0.923694779116466}
- {id: 9, label: UNLABELED, length: 0.016341678123667727, volume: 0.0006009976561091411,
  height: 0.8965863453815262}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
