id: syn-0120
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17447670011412802, volume: 0.09988883595362873,
  height: 0.7002849002849003}
- {id: 1, label: LEG_B, length: 0.244957745195452, volume: 0.23789105923455614, height: 0.24858299595141695}
- {id: 2, label: BODY, length: 0.08135143315780899, volume: 0.21057646498332538, height: 0.6240384615384615}
- {id: 3, label: HEAD, length: 0.08410088398428126, volume: 0.11275210417659204, height: 0.8836538461538461}
- {id: 4, label: LEG_A, length: 0.24086982668146253, volume: 0.24217881530887728,
  height: 0.2575091575091575}
- {id: 5, label: ARM_A, length: 0.1742434108668672, volume: 0.09671272034302049, height: 0.7016483516483518}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
