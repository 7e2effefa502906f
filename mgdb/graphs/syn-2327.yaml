id: syn-2327
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+legs_together+a_pose+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: legs_together
  left_arm_pose: a_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.25535660884973743, volume: 0.11200914982844072,
  height: 0.8105423987776931}
- {id: 1, label: BODY_LEGS, length: 0.39798561659653253, volume: 0.6540602363705681,
  height: 0.35271078128220984}
- {id: 2, label: UNLABELED, length: 0.018697288985757097, volume: 0.00670987418985894,
  height: 0.7662337662337662}
- {id: 3, label: HEAD, length: 0.12260698010222369, volume: 0.13252001524971407, height: 0.8896103896103896}
- {id: 4, label: ARM_A, length: 0.20535350546574935, volume: 0.09470072436141823,
  height: 0.7462537462537463}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
