id: syn-1538
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.019229265014130657, volume: 0.0009548492702223434,
  height: 0.793010752688172}
- {id: 1, label: ARM_B, length: 0.16716160615090972, volume: 0.09057427363251944,
  height: 0.739160596600763}
- {id: 2, label: UNLABELED, length: 0.020692803547604978, volume: 0.0013640703860319195,
  height: 0.8043010752688171}
- {id: 3, label: LEG_B, length: 0.23029403989948471, volume: 0.24457782021552313,
  height: 0.21790651744568793}
- {id: 4, label: BODY, length: 0.08270293603171691, volume: 0.22534442777247307, height: 0.5651135005973715}
- {id: 5, label: HEAD, length: 0.0693636289313776, volume: 0.1133542490792525, height: 0.7519713261648744}
- {id: 6, label: LEG_A, length: 0.22695527313730665, volume: 0.23393807120447419,
  height: 0.21790651744568793}
- {id: 7, label: ARM_A, length: 0.18360044728746877, volume: 0.08989223843950347,
  height: 0.8249701314217445}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
