id: syn-1900
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19577387226672988, volume: 0.16506410256410256,
  height: 0.6974820670472843}
- {id: 1, label: LEG_B, length: 0.22150154760455923, volume: 0.18900829562594265,
  height: 0.23696271522358484}
- {id: 2, label: LOWBODY, length: 0.020612127106725393, volume: 0.02988310708898944,
  height: 0.5024154589371981}
- {id: 3, label: BODY, length: 0.08320442036775273, volume: 0.18033559577677225, height: 0.6317934782608696}
- {id: 4, label: HEAD, length: 0.07728873194826748, volume: 0.11227375565610859, height: 0.8899456521739131}
- {id: 5, label: LEG_A, length: 0.22720445269496567, volume: 0.22294494720965308,
  height: 0.2732919254658385}
- {id: 6, label: ARM_A, length: 0.17441484801099952, volume: 0.10049019607843136,
  height: 0.8267080745341615}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
