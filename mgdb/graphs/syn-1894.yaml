id: syn-1894
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16228598291208837, volume: 0.106942729603951, height: 0.7436929683306496}
- {id: 1, label: BODY, length: 0.08976004060293896, volume: 0.19916421312565297, height: 0.6317934782608696}
- {id: 2, label: HEAD, length: 0.08043678481749449, volume: 0.1146357678791908, height: 0.8899456521739131}
- {id: 3, label: LEG_B, length: 0.24953950649777742, volume: 0.25396523886408967,
  height: 0.2615436467812605}
- {id: 4, label: LEG_A, length: 0.23645873350896948, volume: 0.22414284357488842,
  height: 0.2732919254658385}
- {id: 5, label: ARM_A, length: 0.18151895166073118, volume: 0.10114920695222718,
  height: 0.8267080745341615}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
