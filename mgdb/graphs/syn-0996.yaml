id: syn-0996
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18783314723556402, volume: 0.10690501226778829,
  height: 0.8006828851899275}
- {id: 1, label: LEG_B, length: 0.22920533932222012, volume: 0.223186119873817, height: 0.2746478873239437}
- {id: 2, label: BODY, length: 0.07942296550778508, volume: 0.20679985979670523, height: 0.6558098591549295}
- {id: 3, label: HEAD, length: 0.08170164152714636, volume: 0.12486855941114616, height: 0.8934859154929576}
- {id: 4, label: LEG_A, length: 0.23357364801679575, volume: 0.23422712933753942,
  height: 0.26190476190476186}
- {id: 5, label: ARM_A, length: 0.1882632583904887, volume: 0.10401331931300385, height: 0.8006828851899275}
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
