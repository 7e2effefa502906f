id: syn-3646
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l+lunge_l+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
  left_arm_pose: lunge_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.15910625463534503, volume: 0.11173082752349196,
  height: 0.7374485596707817}
- {id: 1, label: HEAD, length: 0.09300463251506022, volume: 0.12537132464383147, height: 0.8882391163092918}
- {id: 2, label: LEG_B, length: 0.21879441622763646, volume: 0.241588360109124, height: 0.27858293075684387}
- {id: 3, label: BODY, length: 0.07469919827355233, volume: 0.1767808426795999, height: 0.655047204066812}
- {id: 4, label: LEG_A, length: 0.2357106557232355, volume: 0.23995150045468322, height: 0.2505446623093681}
- {id: 5, label: ARM_A, length: 0.16691819437884597, volume: 0.10112155198545013,
  height: 0.8558384773662551}
- {id: 6, label: UNLABELED, length: 0.020725727848124945, volume: 0.0010306153379812065,
  height: 0.9053497942386831}
- {id: 7, label: UNLABELED, length: 0.031040920398199674, volume: 0.002424977265838133,
  height: 0.9071134626690184}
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
- [5, 7]
- [6, 7]
