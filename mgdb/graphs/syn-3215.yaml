id: syn-3215
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.16546437318370552, volume: 0.1439873417721519, height: 0.7072879330943848}
- {id: 1, label: BODY, length: 0.016091695887245613, volume: 0.010473176612417118,
  height: 0.763888888888889}
- {id: 2, label: HEAD, length: 0.07349078669707503, volume: 0.11490355635925256, height: 0.8955439814814815}
- {id: 3, label: LOWBODY, length: 0.07281250241096972, volume: 0.15551537070524413,
  height: 0.6451719576719577}
- {id: 4, label: LEG_B, length: 0.23508415132201316, volume: 0.2143610608800482, height: 0.2607323232323232}
- {id: 5, label: LEG_A, length: 0.22601570407137647, volume: 0.25113019891500904,
  height: 0.2884837962962963}
- {id: 6, label: ARM_A, length: 0.1811600842548968, volume: 0.1089511754068716, height: 0.8285785785785784}
- {id: 7, label: UNLABELED, length: 0.014344892310968145, volume: 0.0003013863773357444,
  height: 0.8298611111111112}
- {id: 8, label: UNLABELED, length: 0.01553580986174967, volume: 0.00037673297166968055,
  height: 0.8194444444444444}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
