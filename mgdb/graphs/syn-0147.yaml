id: syn-0147
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.14259899959227346, volume: 0.09508497932935232,
  height: 0.7123287671232877}
- {id: 1, label: LEG_B, length: 0.23722827659690326, volume: 0.23365487674169344,
  height: 0.39664321856102686}
- {id: 2, label: BODY, length: 0.07937852327065696, volume: 0.19124177001990506, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.08131846382110483, volume: 0.11146838156484459, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.2669104115060581, volume: 0.27009646302250806, height: 0.26900933095096274}
- {id: 5, label: ARM_A, length: 0.19256532521300343, volume: 0.09845352932169653,
  height: 0.684931506849315}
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
