id: syn-1731
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1938879514431768, volume: 0.1069994262765347, height: 0.6794515103338632}
- {id: 1, label: HEAD, length: 0.07798072573575748, volume: 0.11742206922929814, height: 0.9049549549549549}
- {id: 2, label: BODY, length: 0.09672306952995667, volume: 0.2016637980493402, height: 0.6828078078078079}
- {id: 3, label: ARM_A, length: 0.19285541619169483, volume: 0.0938994071524192, height: 0.862281399046105}
- {id: 4, label: LEG_B, length: 0.2498076184883121, volume: 0.23427041499330656, height: 0.2599194939620471}
- {id: 5, label: LEG_A, length: 0.18874521861110208, volume: 0.24574488429910113,
  height: 0.4733382030679328}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
