id: syn-0381
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.13973025142110737, volume: 0.09589885908109777,
  height: 0.7123287671232877}
- {id: 1, label: LEG_B, length: 0.2324558154535425, volume: 0.2357385137218625, height: 0.39664321856102686}
- {id: 2, label: BODY, length: 0.08115026345363113, volume: 0.18008017267961765, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.07968253232764526, volume: 0.1114708603145236, height: 0.9031963470319636}
- {id: 4, label: LOWBODY, length: 0.022299329335973245, volume: 0.024360160345359236,
  height: 0.5662100456621004}
- {id: 5, label: ARM_A, length: 0.19902687681977962, volume: 0.1492445266728338, height: 0.7311643835616439}
- {id: 6, label: LEG_A, length: 0.24565493118832088, volume: 0.20320690718470552,
  height: 0.2552926525529265}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
