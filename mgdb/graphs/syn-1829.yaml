id: syn-1829
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19239053274001577, volume: 0.10153482880755609,
  height: 0.8560993425858291}
- {id: 1, label: BODY, length: 0.06399297831999746, volume: 0.1457103502558048, height: 0.6974474474474474}
- {id: 2, label: HEAD, length: 0.07774930412761956, volume: 0.12947658402203857, height: 0.897804054054054}
- {id: 3, label: ARM_A, length: 0.18777916145511156, volume: 0.1019283746556474, height: 0.8562312312312311}
- {id: 4, label: BODY_LEGS, length: 0.2804005923667892, volume: 0.33687524596615503,
  height: 0.2988533988533988}
- {id: 5, label: LEG_A, length: 0.19768743099046637, volume: 0.18447461629279813,
  height: 0.45714945714945726}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
