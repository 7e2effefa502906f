id: syn-3745
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_r+head_on_shoulder_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.022280819406063752, volume: 0.0013685588480304655,
  height: 0.7384615384615384}
- {id: 1, label: UNLABELED, length: 0.01661406964670953, volume: 0.0008330358205402833,
  height: 0.7467948717948717}
- {id: 2, label: ARM_A, length: 0.19388836434566334, volume: 0.12453885517077234,
  height: 0.8225918225918225}
- {id: 3, label: LEG_B, length: 0.24782535863504057, volume: 0.23812923955730098,
  height: 0.26018099547511303}
- {id: 4, label: BODY, length: 0.07534404332326615, volume: 0.17678210163037011, height: 0.6794871794871794}
- {id: 5, label: HEAD_UPARM, length: 0.21675818560201715, volume: 0.22384862549089612,
  height: 0.941880341880342}
- {id: 6, label: LEG_A, length: 0.22728915904123947, volume: 0.23449958348208977,
  height: 0.2892976588628763}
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
