id: syn-1596
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.15778727908536322, volume: 0.08387978142076502,
  height: 0.7061688311688311}
- {id: 1, label: BODY, length: 0.01804653464694165, volume: 0.019672131147540982,
  height: 0.7803030303030303}
- {id: 2, label: HEAD, length: 0.07426789788500612, volume: 0.11297814207650272, height: 0.9015151515151514}
- {id: 3, label: LOWBODY, length: 0.09460839609984813, volume: 0.21543715846994535,
  height: 0.640819964349376}
- {id: 4, label: ARM_A, length: 0.17147565293924236, volume: 0.09890710382513661,
  height: 0.8461891643709823}
- {id: 5, label: LEG_B, length: 0.25819898246353107, volume: 0.2674863387978142, height: 0.28919631093544135}
- {id: 6, label: LEG_A, length: 0.2256152568800673, volume: 0.20163934426229507, height: 0.2849927849927849}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
