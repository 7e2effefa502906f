id: syn-1877
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1868573533443662, volume: 0.13082778306374881, height: 0.8915919760990184}
- {id: 1, label: BODY, length: 0.07481310944283749, volume: 0.1746907706945766, height: 0.6065727699530516}
- {id: 2, label: HEAD, length: 0.08422283433117216, volume: 0.08686964795432922, height: 0.844241922120961}
- {id: 3, label: LEG_B, length: 0.24140863755257483, volume: 0.253663177925785, height: 0.25417622011136587}
- {id: 4, label: ARM_A, length: 0.18685735334436626, volume: 0.1258801141769743, height: 0.8924455825864276}
- {id: 5, label: LEG_A, length: 0.22584071198468317, volume: 0.22806850618458613,
  height: 0.2655935613682093}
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
