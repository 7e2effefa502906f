id: syn-0732
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.22587912336588373, volume: 0.08513256516388859,
  height: 0.7586206896551724}
- {id: 1, label: BODY, length: 0.029515004348975343, volume: 0.028079203490323303,
  height: 0.7916666666666666}
- {id: 2, label: HEAD, length: 0.10427750404020023, volume: 0.11914084349479809, height: 0.9071428571428573}
- {id: 3, label: BODY_LEGS, length: 0.38818590543242654, volume: 0.6634970354625798,
  height: 0.36522108843537415}
- {id: 4, label: ARM_A, length: 0.25214246281251407, volume: 0.10415035238841035,
  height: 0.8553221288515406}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
