id: syn-3356
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17595390081285137, volume: 0.10039755533139502,
  height: 0.5736055204140311}
- {id: 1, label: HEAD, length: 0.07837943830780077, volume: 0.11908858956862282, height: 0.7753441802252817}
- {id: 2, label: BODY, length: 0.08241207765918347, volume: 0.20577938645938412, height: 0.5799842395587077}
- {id: 3, label: ARM_A, length: 0.15160986667323184, volume: 0.10199964398030026,
  height: 0.8226950354609929}
- {id: 4, label: LEG_B, length: 0.23166798035365407, volume: 0.2515872544947488, height: 0.24452995322166896}
- {id: 5, label: LEG_A, length: 0.21359214268029353, volume: 0.217587373167982, height: 0.23683416327146534}
- {id: 6, label: UNLABELED, length: 0.01926789210603038, volume: 0.0009493858660179198,
  height: 0.9531914893617022}
- {id: 7, label: UNLABELED, length: 0.012704722273671656, volume: 0.0014834154156529997,
  height: 0.9787234042553192}
- {id: 8, label: UNLABELED, length: 0.016230991267764016, volume: 0.0005933661662611999,
  height: 0.9867021276595745}
- {id: 9, label: UNLABELED, length: 0.018180987865518854, volume: 0.00053402954963508,
  height: 0.9946808510638299}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
