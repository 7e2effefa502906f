id: syn-0389
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.25324304426581057, volume: 0.21769772905246668,
  height: 0.882346189164371}
- {id: 1, label: LEG_B, length: 0.23724122059019453, volume: 0.23445575567736882,
  height: 0.24481658692185004}
- {id: 2, label: LOWBODY, length: 0.07543799351416723, volume: 0.19765074393108847,
  height: 0.6136363636363638}
- {id: 3, label: BODY, length: 0.01638422707119729, volume: 0.010336726703210649,
  height: 0.7441077441077442}
- {id: 4, label: LOWARM_A, length: 0.020217675177148682, volume: 0.020673453406421297,
  height: 0.4848484848484848}
- {id: 5, label: ARM_A, length: 0.18441143711436198, volume: 0.13343774471417383,
  height: 0.6708754208754211}
- {id: 6, label: LEG_A, length: 0.21306440226711965, volume: 0.18574784651527015,
  height: 0.2354312354312354}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
