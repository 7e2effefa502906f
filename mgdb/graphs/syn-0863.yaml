id: syn-0863
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.0279213064453622, volume: 0.0012891027844620143,
  height: 0.5444444444444445}
- {id: 1, label: ARM_B, length: 0.13190596383649694, volume: 0.0718459951873496, height: 0.6843434343434343}
- {id: 2, label: BODY, length: 0.029537897266022895, volume: 0.02982124441388793,
  height: 0.7916666666666666}
- {id: 3, label: HEAD, length: 0.08105559388892292, volume: 0.12444138879339979, height: 0.915740740740741}
- {id: 4, label: LOWBODY, length: 0.07498670191305057, volume: 0.1867480233757305,
  height: 0.6666666666666666}
- {id: 5, label: ARM_A, length: 0.18202843368279312, volume: 0.11833963561361292,
  height: 0.7691570881226053}
- {id: 6, label: LEG_B, length: 0.2368765256468397, volume: 0.22232726022688207, height: 0.271780303030303}
- {id: 7, label: LEG_A, length: 0.2356875773205116, volume: 0.24518734960467514, height: 0.28133074935400526}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
