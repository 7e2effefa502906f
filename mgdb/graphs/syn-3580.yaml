id: syn-3580
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.16630808421054322, volume: 0.097213809812235, height: 0.7879258971369347}
- {id: 1, label: BODY, length: 0.020716674312238757, volume: 0.02265293761356753,
  height: 0.7781124497991969}
- {id: 2, label: LEG_B, length: 0.26576127944751116, volume: 0.26995760145366443,
  height: 0.2725517454433117}
- {id: 3, label: HEAD, length: 0.0845586198146903, volume: 0.12222895215021198, height: 0.9031419796834397}
- {id: 4, label: LOWBODY, length: 0.06482035852112952, volume: 0.14585099939430649,
  height: 0.6741633199464525}
- {id: 5, label: ARM_A, length: 0.1802973419346805, volume: 0.11380981223500908, height: 0.6793054571226083}
- {id: 6, label: LEG_A, length: 0.21753764175920656, volume: 0.22828588734100544,
  height: 0.4576400841461082}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
