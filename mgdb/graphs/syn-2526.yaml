id: syn-2526
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM*2/c3
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.21717748809008336, volume: 0.26608821402747646,
  height: 0.27219022300989515}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.11671008558031094, volume: 0.21843817787418654,
  height: 0.8360655737704916}
- {id: 2, label: LOWARM_A, length: 0.038578335998687284, volume: 0.07122198120028922,
  height: 0.564207650273224}
- {id: 3, label: LOWBODY, length: 0.01701022938584146, volume: 0.010412147505422993,
  height: 0.6475409836065574}
- {id: 4, label: UNLABELED, length: 0.02516408359917398, volume: 0.00925524222704266,
  height: 0.7008196721311475}
- {id: 5, label: LOWARM_A, length: 0.023865354993693133, volume: 0.028994938539407083,
  height: 0.4781420765027322}
- {id: 6, label: LOWBODY, length: 0.08853177085552512, volume: 0.042010122921185826,
  height: 0.6645649432534679}
- {id: 7, label: BODY, length: 0.08893339077966739, volume: 0.03651482284887925, height: 0.6756440281030445}
- {id: 8, label: LEG_A, length: 0.19644879288999711, volume: 0.20007230657989875,
  height: 0.24904785560523268}
- {id: 9, label: LOWARM_B, length: 0.10383395781809508, volume: 0.06413593637020969,
  height: 0.5689890710382514}
- {id: 10, label: ARM_A, length: 0.08374651000892513, volume: 0.05285610990600144,
  height: 0.7477931904161413}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [4, 7]
- [4, 10]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 10]
- [7, 9]
- [7, 10]
- [8, 9]
- [9, 10]
