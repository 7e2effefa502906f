id: syn-1171
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: a_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.02470743127852126, volume: 0.0005381648578347834,
  height: 0.5894607843137254}
- {id: 1, label: UNLABELED, length: 0.01729408154878997, volume: 0.0018835770024217416,
  height: 0.6160130718954249}
- {id: 2, label: UNLABELED, length: 0.02159700511361353, volume: 0.0010763297156695668,
  height: 0.6029411764705883}
- {id: 3, label: ARM_B, length: 0.14333377442101033, volume: 0.0956139564086465, height: 0.7683823529411765}
- {id: 4, label: LOWBODY, length: 0.07465246833150437, volume: 0.18844739438514665,
  height: 0.6621417797888386}
- {id: 5, label: LEG_B, length: 0.22565058998117912, volume: 0.21176787155798724,
  height: 0.27966314731020614}
- {id: 6, label: BODY, length: 0.019232657682749208, volume: 0.01928424073907974,
  height: 0.7855392156862746}
- {id: 7, label: HEAD, length: 0.07667482208161823, volume: 0.1253924118755045, height: 0.9044117647058826}
- {id: 8, label: LEG_A, length: 0.23491760527831373, volume: 0.24746614046102788,
  height: 0.2733426704014939}
- {id: 9, label: ARM_A, length: 0.16193956428270032, volume: 0.1085299129966813, height: 0.8542934415145369}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [4, 9]
- [5, 8]
- [6, 7]
- [6, 9]
