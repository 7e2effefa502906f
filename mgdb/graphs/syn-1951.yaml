id: syn-1951
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11495551003206984, volume: 0.08206174591909156,
  height: 0.6305403764420159}
- {id: 1, label: LEG_B, length: 0.2571948321395785, volume: 0.25736337828246986, height: 0.24726775956284155}
- {id: 2, label: BODY, length: 0.017501727239833766, volume: 0.016057487579843863,
  height: 0.7030965391621129}
- {id: 3, label: HEAD_UPARM, length: 0.09779604998996289, volume: 0.15711497515968773,
  height: 0.8682095789135329}
- {id: 4, label: LOWBODY, length: 0.06703107894590087, volume: 0.1257097232079489,
  height: 0.5815118397085609}
- {id: 5, label: LEG_A, length: 0.26257668762132347, volume: 0.25887154009936125,
  height: 0.2468123861566485}
- {id: 6, label: ARM_A, length: 0.18294411403133073, volume: 0.10282114975159688,
  height: 0.6167056986729117}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
