id: syn-1210
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.2017630292841863, volume: 0.09212912586144359, height: 0.7172905525846701}
- {id: 1, label: BODY, length: 0.08152591021256915, volume: 0.16458106637649617, height: 0.5890196078431372}
- {id: 2, label: HEAD, length: 0.08006903134601619, volume: 0.1214182081973159, height: 0.7756862745098041}
- {id: 3, label: ARM_A, length: 0.17187028758447404, volume: 0.11824446862531736,
  height: 0.8356997971602435}
- {id: 4, label: LEG_B, length: 0.2586232541628856, volume: 0.27421109902067464, height: 0.2478097622027534}
- {id: 5, label: LEG_A, length: 0.2061484874098686, volume: 0.22941603191875226, height: 0.39256965944272454}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
