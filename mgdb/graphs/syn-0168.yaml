id: syn-0168
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18061524130435766, volume: 0.10611084793936522,
  height: 0.6030573908537376}
- {id: 1, label: HEAD, length: 0.0803866382156347, volume: 0.10911100584241276, height: 0.7647733792312106}
- {id: 2, label: BODY, length: 0.10533266001904654, volume: 0.22959103110690035, height: 0.572735385988398}
- {id: 3, label: LEG_B, length: 0.23326891314175346, volume: 0.21790620558976787,
  height: 0.22920952101087275}
- {id: 4, label: ARM_A, length: 0.1559916469095185, volume: 0.08605716090320543, height: 0.843224750855273}
- {id: 5, label: LEG_A, length: 0.24440490040968904, volume: 0.25122374861834834,
  height: 0.2252488213724462}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
