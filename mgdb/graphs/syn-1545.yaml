id: syn-1545
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.2366302070975213, volume: 0.19680922375653573, height: 0.20910172516359313}
- {id: 1, label: ARM_B, length: 0.1941948584374878, volume: 0.15350583188094918, height: 0.5946915351506455}
- {id: 2, label: BODY, length: 0.07913667924416579, volume: 0.1960048263842338, height: 0.5480631276901003}
- {id: 3, label: UNLABELED, length: 0.013159391948182558, volume: 0.0056307816061134195,
  height: 0.6585365853658537}
- {id: 4, label: HEAD, length: 0.08037735442539784, volume: 0.11315189703713635, height: 0.7682926829268293}
- {id: 5, label: LEG_A, length: 0.2345232854116553, volume: 0.2446708674084998, height: 0.2472283813747229}
- {id: 6, label: ARM_A, length: 0.16197822343558932, volume: 0.0902265719265317, height: 0.8194335169158141}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
