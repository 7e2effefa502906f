id: syn-1206
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: LOWARM_A, length: 0.08879133323634732, volume: 0.04402407566638005,
  height: 0.44452717795979146}
- {id: 1, label: ARM_B, length: 0.08122781239564417, volume: 0.09630266552020636,
  height: 0.6150542495479204}
- {id: 2, label: LOWBODY, length: 0.06152328534605541, volume: 0.0650902837489252,
  height: 0.5074798619102416}
- {id: 3, label: LEG_B, length: 0.18095256596154471, volume: 0.1172828890799656, height: 0.18181818181818182}
- {id: 4, label: LEG_A, length: 0.051193855803807524, volume: 0.08675838349097162,
  height: 0.40506329113924044}
- {id: 5, label: HEAD, length: 0.07408126713483526, volume: 0.12269991401547722, height: 0.7524864376130199}
- {id: 6, label: BODY, length: 0.06346274592027816, volume: 0.1410146173688736, height: 0.5644213381555153}
- {id: 7, label: ARM_A, length: 0.1691035766008762, volume: 0.09071367153912296, height: 0.8515822784810128}
- {id: 8, label: LOWBODY, length: 0.012798463950951884, volume: 0.01289767841788478,
  height: 0.4683544303797469}
- {id: 9, label: LEG_A, length: 0.21686509364965942, volume: 0.2232158211521926, height: 0.23865390552639698}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [1, 6]
- [1, 7]
- [2, 6]
- [2, 8]
- [3, 4]
- [4, 8]
- [4, 9]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
- [8, 9]
