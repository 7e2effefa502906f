id: syn-3727
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.015028061142215946, volume: 0.00040234509713760197,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.018833361634825407, volume: 0.0008046901942752039,
  height: 0.9794520547945206}
- {id: 2, label: ARM_B, length: 0.18424614081986415, volume: 0.10598919416024831,
  height: 0.7645845454064633}
- {id: 3, label: LEG_B, length: 0.19486113150382578, volume: 0.2693987814691344, height: 0.21830832789736893}
- {id: 4, label: LOWBODY, length: 0.0504600720887268, volume: 0.1063915392573859,
  height: 0.5210497265291786}
- {id: 5, label: HEAD, length: 0.07947344977175444, volume: 0.1209909184963789, height: 0.7528066742197961}
- {id: 6, label: LOWARM_A, length: 0.024265373938616948, volume: 0.030808138866536383,
  height: 0.40091324200913253}
- {id: 7, label: BODY, length: 0.08656446578899415, volume: 0.05017818140016094, height: 0.5797455968688845}
- {id: 8, label: ARM_A, length: 0.08584593045550741, volume: 0.06431773767099666,
  height: 0.6592609646598365}
- {id: 9, label: LEG_A, length: 0.17565198637792076, volume: 0.1941602483044028, height: 0.19863013698630133}
- {id: 10, label: LOWARM_B, length: 0.08477002647774814, volume: 0.056558225083342906,
  height: 0.4931506849315068}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [2, 8]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 7]
- [5, 8]
- [6, 9]
- [6, 10]
- [7, 8]
- [7, 10]
- [8, 10]
- [9, 10]
