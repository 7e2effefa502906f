id: syn-2015
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.026267875991766707, volume: 0.0012937806117734037,
  height: 0.7684210526315789}
- {id: 1, label: ARM_B, length: 0.18535435735833852, volume: 0.11422234543942335,
  height: 0.6216791979949874}
- {id: 2, label: HEAD, length: 0.07160374603953419, volume: 0.10969411329821643, height: 0.6970310391363024}
- {id: 3, label: LOWBODY, length: 0.05647244147264523, volume: 0.1386193512614361,
  height: 0.4612010796221322}
- {id: 4, label: LEG_B, length: 0.21797280024002205, volume: 0.25321134830422326,
  height: 0.19835526315789476}
- {id: 5, label: BODY, length: 0.027508385099452456, volume: 0.04204786988263562,
  height: 0.5798245614035088}
- {id: 6, label: LEG_A, length: 0.2257111356000576, volume: 0.2720635800757786, height: 0.20165238678090577}
- {id: 7, label: ARM_A, length: 0.16284138220641653, volume: 0.06810830791978562,
  height: 0.8024803387779796}
- {id: 8, label: UNLABELED, length: 0.026267875991766686, volume: 0.0007393032067276593,
  height: 0.9921052631578948}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]
- [7, 8]
