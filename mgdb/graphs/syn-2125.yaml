id: syn-2125
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24065671198384922, volume: 0.23497723823975716,
  height: 0.28229665071770343}
- {id: 1, label: ARM_B, length: 0.16884671932835058, volume: 0.11388467374810317,
  height: 0.8625226860254083}
- {id: 2, label: LOWBODY, length: 0.07870898839253275, volume: 0.18148710166919574,
  height: 0.6513157894736843}
- {id: 3, label: LEG_A, length: 0.239251528511358, volume: 0.2437025796661608, height: 0.27123205741626794}
- {id: 4, label: BODY, length: 0.01709377163107582, volume: 0.012215477996965098,
  height: 0.7646198830409355}
- {id: 5, label: HEAD, length: 0.08222838582394598, volume: 0.12367223065250378, height: 0.8876096491228069}
- {id: 6, label: ARM_A, length: 0.17321389432888776, volume: 0.09006069802731409,
  height: 0.6961584996975195}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
