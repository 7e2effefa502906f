id: syn-0163
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18589577225110257, volume: 0.09048834982444941,
  height: 0.8611111111111113}
- {id: 1, label: LEG_B, length: 0.22695242855212483, volume: 0.22151292690711774,
  height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.0891377639894028, volume: 0.23491860836259174, height: 0.6535947712418301}
- {id: 3, label: HEAD, length: 0.07433138878194452, volume: 0.11107564634535588, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.23778687417432262, volume: 0.25327162464091924,
  height: 0.25966183574879215}
- {id: 5, label: ARM_A, length: 0.18589577225110257, volume: 0.0887328439195659, height: 0.8611111111111113}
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
