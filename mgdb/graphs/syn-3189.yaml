id: syn-3189
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+t_pose+knee_raised_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: t_pose
  left_arm_pose: knee_raised_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19760294057961783, volume: 0.10544421178582113,
  height: 0.8436536845054637}
- {id: 1, label: LEG_B, length: 0.2407943427214741, volume: 0.2473078073586599, height: 0.2673334848829279}
- {id: 2, label: BODY, length: 0.07440724536539475, volume: 0.18950044869877355, height: 0.6693440428380188}
- {id: 3, label: HEAD, length: 0.08552049172347263, volume: 0.11815734370326055, height: 0.9023462270133165}
- {id: 4, label: LEG_A, length: 0.2407943427214741, volume: 0.2373616512114867, height: 0.26710616049102065}
- {id: 5, label: ARM_A, length: 0.16088063688856663, volume: 0.10222853724199821,
  height: 0.7662650602409637}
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
