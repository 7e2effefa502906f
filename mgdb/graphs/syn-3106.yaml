id: syn-3106
topology: ARM_C+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_C, length: 0.2982750880520545, volume: 0.20004378922784993, height: 0.8008762322015337}
- {id: 1, label: UNLABELED, length: 0.055262344803844635, volume: 0.00620347394540943,
  height: 0.713074520303436}
- {id: 2, label: LEG_B, length: 0.21207904327346366, volume: 0.22952853598014888,
  height: 0.4130808950086058}
- {id: 3, label: LOWBODY, length: 0.032076877024923275, volume: 0.037512771858122906,
  height: 0.6907630522088352}
- {id: 4, label: BODY, length: 0.03886560328901699, volume: 0.05656108597285067, height: 0.7483266398929049}
- {id: 5, label: HEAD, length: 0.06978422121027741, volume: 0.1322434681068457, height: 0.9088855421686748}
- {id: 6, label: LOWBODY, length: 0.05066859889410794, volume: 0.09859874470880163,
  height: 0.6385542168674698}
- {id: 7, label: LEG_A, length: 0.24298822345231172, volume: 0.23930813019997083,
  height: 0.2677881336667424}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
