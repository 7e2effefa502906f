id: syn-0330
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.14978794103158932, volume: 0.10619047619047618,
  height: 0.5502222222222221}
- {id: 1, label: LOWARM_A, length: 0.03784385868430229, volume: 0.014126984126984125,
  height: 0.3441269841269842}
- {id: 2, label: LOWARM_B, length: 0.04497402003198962, volume: 0.012539682539682538,
  height: 0.3274074074074074}
- {id: 3, label: LEG_B, length: 0.01608450180302604, volume: 0.013968253968253967,
  height: 0.3096296296296296}
- {id: 4, label: LEG_A, length: 0.15691501255509901, volume: 0.09984126984126983,
  height: 0.15111111111111108}
- {id: 5, label: LEG_B, length: 0.04746882980682693, volume: 0.09809523809523808,
  height: 0.38000000000000006}
- {id: 6, label: HEAD, length: 0.07319034139052716, volume: 0.11126984126984125, height: 0.7533333333333334}
- {id: 7, label: LOWBODY, length: 0.08382056399255124, volume: 0.2063492063492063,
  height: 0.5394444444444444}
- {id: 8, label: BODY, length: 0.010233095566010564, volume: 0.010793650793650793,
  height: 0.6533333333333333}
- {id: 9, label: ARM_A, length: 0.16135074872415472, volume: 0.07809523809523808,
  height: 0.8505747126436779}
- {id: 10, label: LEG_A, length: 0.2183310864139232, volume: 0.2487301587301587, height: 0.2229629629629629}
edges:
- [0, 1]
- [0, 2]
- [0, 7]
- [0, 8]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 7]
- [5, 10]
- [6, 8]
- [6, 9]
- [7, 8]
- [7, 10]
- [8, 9]
