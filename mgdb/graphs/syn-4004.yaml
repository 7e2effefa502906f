id: syn-4004
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 570
nodes:
- {id: 0, label: LEG_B, length: 0.23056473334239522, volume: 0.2617710005350455, height: 0.3585049580472921}
- {id: 1, label: LEG_A, length: 0.2595894935876651, volume: 0.25227394328517927, height: 0.283596837944664}
- {id: 2, label: BODY, length: 0.07024309893651096, volume: 0.1405831995719636, height: 0.6745169082125604}
- {id: 3, label: ARM_B, length: 0.16469659014353677, volume: 0.11396468699839486,
  height: 0.7059643255295428}
- {id: 4, label: ARM_A, length: 0.16965176691392864, volume: 0.10379882289994649,
  height: 0.6691750278706802}
- {id: 5, label: HEAD, length: 0.1052543170759633, volume: 0.12760834670947033, height: 0.8836317135549875}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
