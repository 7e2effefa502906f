id: syn-0578
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1640647668682496, volume: 0.10135287485907551, height: 0.5769230769230769}
- {id: 1, label: LOWBODY, length: 0.08566454596033046, volume: 0.1993235625704622,
  height: 0.5260233918128654}
- {id: 2, label: BODY, length: 0.026849189485767772, volume: 0.031341600901916566,
  height: 0.6412280701754385}
- {id: 3, label: HEAD, length: 0.07998558101217214, volume: 0.11149943630214203, height: 0.7496626180836707}
- {id: 4, label: LEG_B, length: 0.23583780599345344, volume: 0.23821871476888384,
  height: 0.21111901375059267}
- {id: 5, label: ARM_A, length: 0.16433459570449982, volume: 0.08139797068771137,
  height: 0.8353576248313089}
- {id: 6, label: LEG_A, length: 0.2432635149755266, volume: 0.2368658399098083, height: 0.21651690201112536}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
