id: syn-0434
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17782407935672306, volume: 0.08267449740230405,
  height: 0.7804621848739495}
- {id: 1, label: BODY, length: 0.021805177686761313, volume: 0.026767562683532867,
  height: 0.7867647058823529}
- {id: 2, label: HEAD, length: 0.08104069644663446, volume: 0.1289812514117913, height: 0.9044117647058825}
- {id: 3, label: LOWBODY, length: 0.09396979929573557, volume: 0.210752202394398,
  height: 0.6611111111111112}
- {id: 4, label: LEG_B, length: 0.221351829299442, volume: 0.21685114072735487, height: 0.2721878224974201}
- {id: 5, label: ARM_A, length: 0.15053822647899548, volume: 0.10379489496272871,
  height: 0.7741176470588236}
- {id: 6, label: LEG_A, length: 0.2534701914357082, volume: 0.23017845041789023, height: 0.2544237207077954}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
