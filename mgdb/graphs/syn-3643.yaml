id: syn-3643
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+kick_r+kick_r+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: kick_r
  left_arm_pose: kick_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.09889255213785174, volume: 0.09409427487809284,
  height: 0.8350762527233114}
- {id: 1, label: UNLABELED, length: 0.029384521637629526, volume: 0.003190656793690928,
  height: 0.9235294117647059}
- {id: 2, label: HEAD_UPARM, length: 0.16427292091046164, volume: 0.13972668713503103,
  height: 0.9288350634371395}
- {id: 3, label: LEG_B, length: 0.21794861845809738, volume: 0.2413460959605081, height: 0.3885088919288645}
- {id: 4, label: LOWBODY, length: 0.06999037414641893, volume: 0.17145265185720307,
  height: 0.6475201845444061}
- {id: 5, label: BODY, length: 0.015327561456354704, volume: 0.014929865751610382,
  height: 0.7647058823529412}
- {id: 6, label: LEG_A, length: 0.23023429049807057, volume: 0.2423695141773524, height: 0.2602076124567474}
- {id: 7, label: ARM_A, length: 0.17394916075511563, volume: 0.09289025344651136,
  height: 0.787002801120448}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
