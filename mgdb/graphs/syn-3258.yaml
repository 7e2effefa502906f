id: syn-3258
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.029252688863516958, volume: 0.0024916943521594683,
  height: 0.9197530864197532}
- {id: 1, label: ARM_A, length: 0.16625957294642568, volume: 0.09694956206584113,
  height: 0.8708349926987922}
- {id: 2, label: UNLABELED, length: 0.020645296615639755, volume: 0.0010570824524312895,
  height: 0.9135802469135803}
- {id: 3, label: LEG_B, length: 0.26337948336198913, volume: 0.25354877680459076,
  height: 0.27281529895908985}
- {id: 4, label: BODY, length: 0.0466368516468561, volume: 0.08381153729990938, height: 0.7293095564700504}
- {id: 5, label: HEAD_UPARM, length: 0.08791006928928297, volume: 0.16973723950468136,
  height: 0.8948331047096479}
- {id: 6, label: LOWBODY, length: 0.045654806918080694, volume: 0.08668076109936575,
  height: 0.6234567901234569}
- {id: 7, label: LEG_A, length: 0.25382536932284916, volume: 0.23618242222893385,
  height: 0.2780349794238683}
- {id: 8, label: LOWARM_A, length: 0.08643586103535948, volume: 0.06954092419208699,
  height: 0.6920842411038489}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 7]
- [6, 8]
