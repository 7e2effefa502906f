id: syn-1788
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17991515604853522, volume: 0.10899621212121212,
  height: 0.8248792270531402}
- {id: 1, label: BODY, length: 0.08437223062390517, volume: 0.1918560606060606, height: 0.6313405797101449}
- {id: 2, label: HEAD, length: 0.08062408835029386, volume: 0.11600378787878787, height: 0.8832054560954818}
- {id: 3, label: LEG_B, length: 0.24529016364722295, volume: 0.2526515151515151, height: 0.2615436467812605}
- {id: 4, label: ARM_A, length: 0.18032643454836822, volume: 0.10700757575757576,
  height: 0.8248792270531402}
- {id: 5, label: LEG_A, length: 0.2294719267816746, volume: 0.2234848484848485, height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
