id: syn-1476
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.11568701858671838, volume: 0.1006953386556786, height: 0.7070512820512822}
- {id: 1, label: LEG_B, length: 0.24663244946562, volume: 0.22920422353850117, height: 0.3943376068376068}
- {id: 2, label: LOWBODY, length: 0.06618785995228074, volume: 0.0446819469482359,
  height: 0.6068376068376069}
- {id: 3, label: BODY, length: 0.06192157996886035, volume: 0.07339685809940767, height: 0.6806526806526805}
- {id: 4, label: LOWBODY, length: 0.022713918121777674, volume: 0.038372392480041206,
  height: 0.594017094017094}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.09987098133655103, volume: 0.17602369302086016,
  height: 0.8839406207827261}
- {id: 6, label: LEG_A, length: 0.27129917398147346, volume: 0.23989183620911667,
  height: 0.25393162393162394}
- {id: 7, label: ARM_A, length: 0.11568701858671838, volume: 0.09773371104815864,
  height: 0.7070512820512822}
edges:
- [0, 3]
- [0, 5]
- [0, 7]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
