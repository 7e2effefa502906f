id: syn-1592
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.21048717037244047, volume: 0.11097291321171918,
  height: 0.8111111111111111}
- {id: 1, label: LOWBODY, length: 0.0645163672261305, volume: 0.146489773355445, height: 0.5611111111111111}
- {id: 2, label: HEAD, length: 0.07315719250467362, volume: 0.11663902708678828, height: 0.7386243386243385}
- {id: 3, label: BODY, length: 0.021049090790771545, volume: 0.02985074626865672,
  height: 0.6407407407407407}
- {id: 4, label: LEG_B, length: 0.2612336453880411, volume: 0.3063847429519071, height: 0.23055555555555554}
- {id: 5, label: ARM_A, length: 0.17356974177148748, volume: 0.07435046987285793,
  height: 0.7009557945041813}
- {id: 6, label: LEG_A, length: 0.1959867919464552, volume: 0.21531232725262578, height: 0.40175438596491225}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
