id: syn-3552
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l+arms_forward+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
  left_arm_pose: arms_forward
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16240086312289975, volume: 0.11169051661411596,
  height: 0.7374485596707817}
- {id: 1, label: HEAD, length: 0.0949304766773045, volume: 0.1299417899587679, height: 0.8882391163092918}
- {id: 2, label: LEG_B, length: 0.22332498570389778, volume: 0.24157167111326708,
  height: 0.27858293075684387}
- {id: 3, label: BODY, length: 0.07624599235282738, volume: 0.174812030075188, height: 0.655047204066812}
- {id: 4, label: LEG_A, length: 0.2405915092681366, volume: 0.2399951491632307, height: 0.2505446623093681}
- {id: 5, label: ARM_A, length: 0.18099630280140544, volume: 0.10156439485811304,
  height: 0.8306705398208666}
- {id: 6, label: UNLABELED, length: 0.021509870073528538, volume: 0.0004244482173174873,
  height: 0.8034979423868314}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
