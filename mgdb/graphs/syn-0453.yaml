id: syn-0453
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2513580253652789, volume: 0.228775398132894, height: 0.44630506006552606}
- {id: 1, label: ARM_B, length: 0.13182108736693743, volume: 0.09269632070291048,
  height: 0.838805970149254}
- {id: 2, label: BODY, length: 0.018897145746951487, volume: 0.021965952773201538,
  height: 0.8283582089552238}
- {id: 3, label: LOWBODY, length: 0.08209343777066318, volume: 0.16397583745194946,
  height: 0.7089552238805971}
- {id: 4, label: LEG_A, length: 0.2632746020861838, volume: 0.2641405820977485, height: 0.31273863241929883}
- {id: 5, label: HEAD, length: 0.06476513911171063, volume: 0.12652388797364086, height: 0.9253731343283583}
- {id: 6, label: ARM_A, length: 0.18779056255227464, volume: 0.10192202086765513,
  height: 0.8203980099502488}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
