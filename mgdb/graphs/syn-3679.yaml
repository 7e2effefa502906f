id: syn-3679
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.025103793423451502, volume: 0.0014083644602290123,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.018719067945065077, volume: 0.0008572653236176596,
  height: 0.7191358024691358}
- {id: 2, label: ARM_A, length: 0.2184539696246441, volume: 0.11273039005572226, height: 0.7921254587921255}
- {id: 3, label: LEG_B, length: 0.2578105043538319, volume: 0.24805584471250997, height: 0.27840400787260694}
- {id: 4, label: BODY_ARM, length: 0.08447720246065522, volume: 0.18933317004470027,
  height: 0.6538368433793269}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.12077905570763152, volume: 0.20653970975445474,
  height: 0.8765432098765432}
- {id: 6, label: LEG_A, length: 0.2746564064847207, volume: 0.24107525564876614, height: 0.2445267489711934}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
