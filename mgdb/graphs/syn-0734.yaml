id: syn-0734
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17977566263045075, volume: 0.08899988647973664,
  height: 0.8137900746596399}
- {id: 1, label: BODY, length: 0.022672631097598865, volume: 0.029288227948688843,
  height: 0.7886473429951691}
- {id: 2, label: HEAD, length: 0.07493833664732769, volume: 0.11930979679872857, height: 0.9057971014492756}
- {id: 3, label: LOWBODY, length: 0.07734341752227063, volume: 0.18798955613577026,
  height: 0.6666666666666666}
- {id: 4, label: LEG_B, length: 0.23653195492604556, volume: 0.2122828924963106, height: 0.28272946859903386}
- {id: 5, label: LEG_A, length: 0.2493397003506009, volume: 0.2537177886252696, height: 0.27836822329575944}
- {id: 6, label: ARM_A, length: 0.15939829682570567, volume: 0.10841185151549552,
  height: 0.8544061302681992}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
