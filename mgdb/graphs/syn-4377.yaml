id: syn-4377
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1200
nodes:
- {id: 0, label: ARM_A, length: 0.1665811534157457, volume: 0.09689711486118673, height: 0.8042016806722689}
- {id: 1, label: LOWBODY, length: 0.07900729740435451, volume: 0.18835057158410454,
  height: 0.5941176470588235}
- {id: 2, label: LEG_A, length: 0.24128904222965683, volume: 0.25476320087098536,
  height: 0.25374331550802137}
- {id: 3, label: HEAD, length: 0.08391885801684172, volume: 0.12506804572672836, height: 0.7941176470588235}
- {id: 4, label: BODY, length: 0.01484312475962682, volume: 0.021094175285792056,
  height: 0.6941176470588235}
- {id: 5, label: LEG_B, length: 0.24996716722740797, volume: 0.23639085465432774,
  height: 0.23186274509803928}
- {id: 6, label: ARM_B, length: 0.16439335694636642, volume: 0.07743603701687535,
  height: 0.8466386554621849}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
