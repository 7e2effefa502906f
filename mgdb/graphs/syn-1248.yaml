id: syn-1248
topology: ARM+HEAD+HEAD_UPARM+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r+hand_on_belly_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.09737490716991512, volume: 0.022495982860203535,
  height: 0.9377777777777777}
- {id: 1, label: ARM_A, length: 0.09880877439246025, volume: 0.09248348509194787,
  height: 0.8408888888888887}
- {id: 2, label: LOWARM_B, length: 0.09760545481386824, volume: 0.04508123549366185,
  height: 0.9766666666666666}
- {id: 3, label: LEG_B, length: 0.2456508245567121, volume: 0.23415461524727726, height: 0.40900900900900905}
- {id: 4, label: HEAD_UPARM, length: 0.09602921554216758, volume: 0.14006427423674345,
  height: 0.8733333333333334}
- {id: 5, label: LOWARM_A, length: 0.09941224172952193, volume: 0.2188894840207106,
  height: 0.6666666666666666}
- {id: 6, label: LEG_A, length: 0.26511858179535486, volume: 0.24683092304945545,
  height: 0.268148148148148}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
