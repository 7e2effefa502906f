id: syn-2458
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17858744837371152, volume: 0.13652258016516627,
  height: 0.49831649831649844}
- {id: 1, label: LEG_B, length: 0.05802742745310579, volume: 0.10162934305483222,
  height: 0.37082761774119793}
- {id: 2, label: LEG_A, length: 0.1667794806803869, volume: 0.11591399449445726, height: 0.18650793650793648}
- {id: 3, label: HEAD, length: 0.07711320970293059, volume: 0.1169555836619299, height: 0.7460317460317459}
- {id: 4, label: LOWBODY, length: 0.08217088199126378, volume: 0.18837884086005505,
  height: 0.5241769547325102}
- {id: 5, label: BODY, length: 0.024250652168106977, volume: 0.020013391860724646,
  height: 0.6419753086419754}
- {id: 6, label: ARM_A, length: 0.1843168637669494, volume: 0.0824343426828361, height: 0.8379131819992036}
- {id: 7, label: LEG_A, length: 0.22875403586354492, volume: 0.2381519232199985, height: 0.21840811000702595}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
