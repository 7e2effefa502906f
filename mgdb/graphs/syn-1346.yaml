id: syn-1346
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18663947855442692, volume: 0.0968805826576886, height: 0.856372549019608}
- {id: 1, label: BODY, length: 0.08233596976019004, volume: 0.20612889927167788, height: 0.6332179930795848}
- {id: 2, label: HEAD, length: 0.08377537065182118, volume: 0.11474508726123402, height: 0.8887867647058825}
- {id: 3, label: LEG_B, length: 0.2237589685480573, volume: 0.24914112958636803, height: 0.2912581699346405}
- {id: 4, label: ARM_A, length: 0.19591185899431104, volume: 0.08877284595300261,
  height: 0.8901384083044984}
- {id: 5, label: LEG_A, length: 0.22757835349119349, volume: 0.24433145527002886,
  height: 0.24533715925394545}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
