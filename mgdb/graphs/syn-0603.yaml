id: syn-0603
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.18738797044566405, volume: 0.11227272727272726,
  height: 0.7610958904109589}
- {id: 1, label: LEG_B, length: 0.28703367670046726, volume: 0.25136363636363634,
  height: 0.4558414077291458}
- {id: 2, label: LOWARM_A, length: 0.09933912763853096, volume: 0.20659090909090908,
  height: 0.6843226788432267}
- {id: 3, label: HEAD_UPARM, length: 0.10961719574250596, volume: 0.1777272727272727,
  height: 0.8904109589041096}
- {id: 4, label: LEG_A, length: 0.3166220294728319, volume: 0.2520454545454545, height: 0.26900933095096274}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
