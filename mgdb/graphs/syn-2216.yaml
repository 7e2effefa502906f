id: syn-2216
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.21369859819213072, volume: 0.11648948201764306,
  height: 0.8210526315789474}
- {id: 1, label: LEG_B, length: 0.23310060170036115, volume: 0.2374274296916233, height: 0.2529411764705882}
- {id: 2, label: LOWBODY, length: 0.06659163327784758, volume: 0.17416874010404887,
  height: 0.5941176470588235}
- {id: 3, label: BODY, length: 0.012651499792134611, volume: 0.012440624293146347,
  height: 0.6941176470588235}
- {id: 4, label: HEAD, length: 0.07766269783132075, volume: 0.12810073135791297, height: 0.7999999999999999}
- {id: 5, label: LEG_A, length: 0.2377264679844939, volume: 0.2402925431651964, height: 0.23904881101376713}
- {id: 6, label: ARM_A, length: 0.1585685012217113, volume: 0.09108044937042901, height: 0.6588235294117647}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
