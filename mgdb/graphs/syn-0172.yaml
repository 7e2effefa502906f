id: syn-0172
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18327177533418842, volume: 0.10865738518162907,
  height: 0.572}
- {id: 1, label: HEAD, length: 0.07527843605831619, volume: 0.10657705232837254, height: 0.7589743589743589}
- {id: 2, label: BODY, length: 0.0961228650342165, volume: 0.21443430948951833, height: 0.5474509803921568}
- {id: 3, label: ARM_A, length: 0.17564432450683742, volume: 0.08529364698351735,
  height: 0.8505747126436779}
- {id: 4, label: LEG_B, length: 0.2365978530383341, volume: 0.23651784285485675, height: 0.215438596491228}
- {id: 5, label: LEG_A, length: 0.2330847460281072, volume: 0.24851976316210594, height: 0.22317460317460314}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
