id: syn-3604
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+t_pose+knee_raised_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: t_pose
  left_arm_pose: knee_raised_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18623365445947834, volume: 0.1087622365023122, height: 0.9067850348763473}
- {id: 1, label: LEG_B, length: 0.23609050785107075, volume: 0.2470722479130383, height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.07156857192776504, volume: 0.17320281064200352, height: 0.6693440428380188}
- {id: 3, label: HEAD, length: 0.08424525654339741, volume: 0.12197465617680622, height: 0.8969210174029452}
- {id: 4, label: LEG_A, length: 0.2357244752424587, volume: 0.2384241186715513, height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.18613753397582963, volume: 0.11056393009428866,
  height: 0.745314591700134}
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
