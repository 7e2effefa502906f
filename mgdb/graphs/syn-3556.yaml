id: syn-3556
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l+arms_forward+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
  left_arm_pose: arms_forward
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020443726376943402, volume: 0.0013961393711302659,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.015244210173543826, volume: 0.0008498239650358139,
  height: 0.7191358024691358}
- {id: 2, label: ARM_B, length: 0.18009231004643003, volume: 0.11217676338472744,
  height: 0.7924591257924594}
- {id: 3, label: LEG_B, length: 0.20890310368628848, volume: 0.24177491805268908,
  height: 0.27858293075684387}
- {id: 4, label: BODY, length: 0.07132217828624561, volume: 0.17312128202015298, height: 0.655047204066812}
- {id: 5, label: HEAD, length: 0.08951115356920814, volume: 0.13044797863299745, height: 0.8882391163092918}
- {id: 6, label: LEG_A, length: 0.2250545896074582, volume: 0.24025737525798227, height: 0.2505446623093681}
- {id: 7, label: ARM_A, length: 0.16930792267502626, volume: 0.09955080733276678,
  height: 0.8306705398208666}
- {id: 8, label: UNLABELED, length: 0.020120805578856017, volume: 0.00042491198251790697,
  height: 0.8034979423868314}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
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
