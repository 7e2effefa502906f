id: syn-1209
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_r+reach_side_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_r
  left_arm_pose: reach_side_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17020356861879257, volume: 0.10243686309260079,
  height: 0.6294142085583714}
- {id: 1, label: LOWBODY, length: 0.0820776739005286, volume: 0.20850686752326097,
  height: 0.5602409638554217}
- {id: 2, label: BODY, length: 0.018680876621513832, volume: 0.021267168808152416,
  height: 0.6686746987951807}
- {id: 3, label: HEAD, length: 0.07779697144662845, volume: 0.11448825875055384, height: 0.7650602409638555}
- {id: 4, label: ARM_A, length: 0.1840401776169217, volume: 0.09029685423128046, height: 0.8590361445783132}
- {id: 5, label: LEG_B, length: 0.23580538932653944, volume: 0.2365086397873283, height: 0.22432587492828446}
- {id: 6, label: LEG_A, length: 0.23139534246907534, volume: 0.22649534780682323,
  height: 0.23493975903614459}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
