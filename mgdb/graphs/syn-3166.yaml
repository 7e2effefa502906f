id: syn-3166
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02181056519436795, volume: 0.0005806357961968356,
  height: 0.9907407407407408}
- {id: 1, label: UNLABELED, length: 0.017738712519677135, volume: 0.0018870663376397156,
  height: 0.9583333333333331}
- {id: 2, label: UNLABELED, length: 0.016222622794209603, volume: 0.0010161126433444621,
  height: 0.9386574074074073}
- {id: 3, label: ARM_B, length: 0.16736650095788058, volume: 0.09783713165916678,
  height: 0.763888888888889}
- {id: 4, label: LEG_B, length: 0.22176537400072122, volume: 0.2668021483524459, height: 0.22577519379844954}
- {id: 5, label: BODY, length: 0.058579366445145914, volume: 0.15952968500508055,
  height: 0.528395061728395}
- {id: 6, label: LEG_A, length: 0.2301628214820327, volume: 0.2572942371897227, height: 0.2196969696969696}
- {id: 7, label: UNLABELED, length: 0.012910880564689009, volume: 0.007693424299608071,
  height: 0.6512345679012346}
- {id: 8, label: HEAD, length: 0.08072273121214542, volume: 0.11358687763100594, height: 0.7847222222222222}
- {id: 9, label: ARM_A, length: 0.17272042482913044, volume: 0.09377268108578894,
  height: 0.5261437908496732}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
