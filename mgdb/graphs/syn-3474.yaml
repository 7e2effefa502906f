id: syn-3474
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1826599877200907, volume: 0.09355592273944503, height: 0.6802455357142856}
- {id: 1, label: LEG_B, length: 0.25951403918700744, volume: 0.26710728733405503,
  height: 0.2503720238095237}
- {id: 2, label: BODY, length: 0.029843070556920925, volume: 0.03281864281237536,
  height: 0.7177083333333332}
- {id: 3, label: HEAD_UPARM, length: 0.09156643292724098, volume: 0.13708620591419293,
  height: 0.8749999999999999}
- {id: 4, label: LOWBODY, length: 0.0645735827763128, volume: 0.0991396501623839,
  height: 0.5868055555555555}
- {id: 5, label: LEG_A, length: 0.2694964756482563, volume: 0.2718933394108598, height: 0.25690406976744173}
- {id: 6, label: ARM_A, length: 0.10234641118417087, volume: 0.09839895162668792,
  height: 0.6373697916666667}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
