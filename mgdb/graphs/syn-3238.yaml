id: syn-3238
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16500280722549288, volume: 0.08567665969478659,
  height: 0.7097781943142768}
- {id: 1, label: BODY, length: 0.018333319642577135, volume: 0.013401502827484701,
  height: 0.6649484536082475}
- {id: 2, label: HEAD, length: 0.08314026338763984, volume: 0.1196839414362073, height: 0.7628865979381444}
- {id: 3, label: LOWBODY, length: 0.06979170033983424, volume: 0.15934619257882096,
  height: 0.5768613974799544}
- {id: 4, label: ARM_A, length: 0.18782875090199674, volume: 0.11898675342784104,
  height: 0.8210194730813288}
- {id: 5, label: LEG_B, length: 0.2538018430880009, volume: 0.2597412657835619, height: 0.22939765285612396}
- {id: 6, label: LEG_A, length: 0.2221013154144582, volume: 0.24316368425129756, height: 0.39989541311818316}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
