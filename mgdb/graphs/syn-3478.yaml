id: syn-3478
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.11938854934380759, volume: 0.1040296544302284, height: 0.7085048010973936}
- {id: 1, label: LEG_B, length: 0.2685342471844055, volume: 0.24841564032045918, height: 0.27867239219896234}
- {id: 2, label: BODY, length: 0.08941355998967204, volume: 0.11419347124237714, height: 0.6607510288065843}
- {id: 3, label: HEAD_UPARM, length: 0.11081759139818546, volume: 0.18653593208178884,
  height: 0.8882391163092918}
- {id: 4, label: LEG_A, length: 0.2924575027401219, volume: 0.24154011718282917, height: 0.2506253530218671}
- {id: 5, label: ARM_A, length: 0.11938854934380756, volume: 0.10528518474231735,
  height: 0.7085048010973936}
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
