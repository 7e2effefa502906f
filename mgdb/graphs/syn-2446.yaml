id: syn-2446
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l+lunge_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
  left_arm_pose: lunge_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16761513217278037, volume: 0.09839799559638601,
  height: 0.9030075187969926}
- {id: 1, label: LEG_B, length: 0.21678744338214131, volume: 0.24007288740414548,
  height: 0.28289473684210525}
- {id: 2, label: BODY, length: 0.05505352719014556, volume: 0.036671475210690155,
  height: 0.7785087719298246}
- {id: 3, label: LOWBODY, length: 0.06567103505389596, volume: 0.1659706931895832,
  height: 0.665296052631579}
- {id: 4, label: HEAD, length: 0.0744182723599008, volume: 0.1253511502543467, height: 0.8939628482972135}
- {id: 5, label: LEG_A, length: 0.2183519208705928, volume: 0.24007288740414548, height: 0.2673572228443448}
- {id: 6, label: ARM_A, length: 0.13787133191845147, volume: 0.08966669197479311,
  height: 0.8690476190476193}
- {id: 7, label: UNLABELED, length: 0.020128343751403127, volume: 0.001062941310454787,
  height: 0.9155701754385964}
- {id: 8, label: UNLABELED, length: 0.012768156960209307, volume: 0.0003796218965909955,
  height: 0.9210526315789473}
- {id: 9, label: UNLABELED, length: 0.013956775000739727, volume: 0.0005314706552273935,
  height: 0.9111842105263156}
- {id: 10, label: UNLABELED, length: 0.017378061339739553, volume: 0.001822185103636778,
  height: 0.912280701754386}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 10]
- [7, 10]
- [8, 9]
- [8, 10]
- [9, 10]
