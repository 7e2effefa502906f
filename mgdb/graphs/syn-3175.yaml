id: syn-3175
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18569340426340836, volume: 0.0980808617158462, height: 0.8457787684591808}
- {id: 1, label: BODY, length: 0.07351734294983238, volume: 0.159675339452325, height: 0.5982413583990298}
- {id: 2, label: LEG_A, length: 0.25612507591228567, volume: 0.28218159751194727,
  height: 0.23955014058106835}
- {id: 3, label: HEAD, length: 0.07550918031526486, volume: 0.123264810741106, height: 0.7728926622195269}
- {id: 4, label: ARM_A, length: 0.13475704341759462, volume: 0.10414928316771602,
  height: 0.6293285752048638}
- {id: 5, label: LEG_A, length: 0.06736031370354982, volume: 0.13555336418114242,
  height: 0.48821796759941105}
- {id: 6, label: LEG_B, length: 0.13718716351989732, volume: 0.08518546613062278,
  height: 0.35193743334518307}
- {id: 7, label: UNLABELED, length: 0.04487248232209129, volume: 0.009330197982249868,
  height: 0.5008591065292096}
- {id: 8, label: UNLABELED, length: 0.02497799359607571, volume: 0.0025790791170446793,
  height: 0.49003436426116836}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
