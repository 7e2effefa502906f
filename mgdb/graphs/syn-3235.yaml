id: syn-3235
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1765713628441017, volume: 0.11738607309369832, height: 0.5578286082474228}
- {id: 1, label: LEG_B, length: 0.14690958390289266, volume: 0.08610317340953527,
  height: 0.3059646539027982}
- {id: 2, label: LEG_A, length: 0.07593761186160969, volume: 0.14220183486238533,
  height: 0.446980854197349}
- {id: 3, label: HEAD, length: 0.08323164855910314, volume: 0.12686118213265155, height: 0.7625833838690115}
- {id: 4, label: BODY, length: 0.08678086842022394, volume: 0.17965107534967667, height: 0.5827605956471936}
- {id: 5, label: ARM_A, length: 0.1754748831083603, volume: 0.10069183335839976, height: 0.8355201499531395}
- {id: 6, label: LEG_A, length: 0.2550940413037086, volume: 0.24710482779365323, height: 0.22913829994164556}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
