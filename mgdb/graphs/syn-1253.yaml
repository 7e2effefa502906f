id: syn-1253
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1393642236461195, volume: 0.10864329676210863, height: 0.812246963562753}
- {id: 1, label: LEG_B, length: 0.20304038608935254, volume: 0.22388725359022388,
  height: 0.4394044321329641}
- {id: 2, label: HEAD, length: 0.07921399110291641, volume: 0.09553117473909552, height: 0.861842105263158}
- {id: 3, label: BODY, length: 0.06399753093710626, volume: 0.13763268218713764, height: 0.6513157894736842}
- {id: 4, label: UNLABELED, length: 0.013446230356271498, volume: 0.005976273303005977,
  height: 0.7499999999999999}
- {id: 5, label: LEG_A, length: 0.2415038014216997, volume: 0.27544376059227543, height: 0.2771556550951847}
- {id: 6, label: HEAD, length: 0.0839141183384237, volume: 0.021585942378021583, height: 0.9254385964912281}
- {id: 7, label: ARM_A, length: 0.08514977244368802, volume: 0.0875925430380876, height: 0.8298245614035086}
- {id: 8, label: LOWARM_A, length: 0.09036994566442233, volume: 0.043707073410043706,
  height: 0.9646381578947368}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [2, 7]
- [2, 8]
- [3, 4]
- [3, 5]
- [4, 7]
- [6, 7]
- [6, 8]
- [7, 8]
