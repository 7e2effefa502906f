id: syn-3668
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+t_pose+reach_side_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: t_pose
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1687745517237854, volume: 0.09839116340497059, height: 0.6602792632204397}
- {id: 1, label: HEAD, length: 0.08066095474485388, volume: 0.1257053667907312, height: 0.7515782828282829}
- {id: 2, label: BODY, length: 0.08333437063556648, volume: 0.1846560211309881, height: 0.5661517132105368}
- {id: 3, label: LEG_B, length: 0.234367340883732, volume: 0.2395845839836715, height: 0.21976171976171976}
- {id: 4, label: ARM_A, length: 0.1913544435672643, volume: 0.10865650138071797, height: 0.8329124579124579}
- {id: 5, label: LEG_A, length: 0.24150833844479788, volume: 0.24300636330892061,
  height: 0.22438218664633755}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
