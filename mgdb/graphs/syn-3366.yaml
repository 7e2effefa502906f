id: syn-3366
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.015694648801339483, volume: 0.0002904275092936803,
  height: 0.5523255813953488}
- {id: 1, label: ARM_B, length: 0.190466474471814, volume: 0.10362453531598513, height: 0.7343199436222693}
- {id: 2, label: UNLABELED, length: 0.015299553791932798, volume: 0.00023234200743494425,
  height: 0.5523255813953488}
- {id: 3, label: LEG_B, length: 0.21106108136322455, volume: 0.17774163568773235,
  height: 0.2462532299741603}
- {id: 4, label: LEG_A, length: 0.21406212590584256, volume: 0.17309479553903345,
  height: 0.24470284237726095}
- {id: 5, label: BODY_LEGS, length: 0.12127754621158778, volume: 0.3098861524163569,
  height: 0.64}
- {id: 6, label: HEAD_UPARM, length: 0.09391977077721239, volume: 0.14323884758364314,
  height: 0.9057527539779683}
- {id: 7, label: ARM_A, length: 0.10761969109318084, volume: 0.09038104089219332,
  height: 0.7686046511627906}
- {id: 8, label: UNLABELED, length: 0.015299553791932773, volume: 0.0005808550185873606,
  height: 0.7761627906976745}
- {id: 9, label: UNLABELED, length: 0.015299553791932803, volume: 0.000929368029739777,
  height: 0.7587209302325583}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [1, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
