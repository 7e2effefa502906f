id: syn-1972
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.24196792841396356, volume: 0.23333333333333334,
  height: 0.3994298384542287}
- {id: 1, label: ARM_B, length: 0.1720862446641791, volume: 0.10492424242424243, height: 0.6859925788497215}
- {id: 2, label: BODY, length: 0.08275374651348508, volume: 0.17149621212121213, height: 0.6826298701298701}
- {id: 3, label: LEG_A, length: 0.27112042440976747, volume: 0.26609848484848486,
  height: 0.2638146167557932}
- {id: 4, label: HEAD, length: 0.07950112720219085, volume: 0.1262310606060606, height: 0.9017857142857142}
- {id: 5, label: ARM_A, length: 0.152570528796414, volume: 0.09791666666666667, height: 0.8279220779220778}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
