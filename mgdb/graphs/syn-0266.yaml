id: syn-0266
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.17614456660052596, volume: 0.12154871469374802,
  height: 0.6779840848806366}
- {id: 1, label: LEG_B, length: 0.2227629801149358, volume: 0.19961916851793085, height: 0.23461538461538461}
- {id: 2, label: BODY, length: 0.020807999807479584, volume: 0.0317359568390987, height: 0.7615384615384615}
- {id: 3, label: UNLABELED, length: 0.0161910716221873, volume: 0.009838146620120598,
  height: 0.49401709401709404}
- {id: 4, label: HEAD, length: 0.07477732341509592, volume: 0.1055220564900032, height: 0.892307692307692}
- {id: 5, label: LOWBODY, length: 0.07084974705808954, volume: 0.18771818470326884,
  height: 0.6300854700854699}
- {id: 6, label: ARM_A, length: 0.18059509763916873, volume: 0.0956839098698826, height: 0.8102564102564102}
- {id: 7, label: LEG_A, length: 0.23787121374251707, volume: 0.24833386226594734,
  height: 0.2576312576312575}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
