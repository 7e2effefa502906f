id: syn-2334
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+legs_together+rest+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: legs_together
  left_arm_pose: rest
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2362855874820695, volume: 0.11026010464851749, height: 0.8111153552330024}
- {id: 1, label: HEAD, length: 0.11240619142591494, volume: 0.1294456661863957, height: 0.8892496392496391}
- {id: 2, label: BODY_LEGS, length: 0.3940523414086782, volume: 0.660195647228331,
  height: 0.3592735389610389}
- {id: 3, label: ARM_A, length: 0.19523769590283999, volume: 0.09638280124364906,
  height: 0.7524675324675325}
- {id: 4, label: UNLABELED, length: 0.0321415124891937, volume: 0.00219913551224691,
  height: 0.6337662337662338}
- {id: 5, label: UNLABELED, length: 0.029876671291303773, volume: 0.0015166451808599382,
  height: 0.6103896103896104}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
