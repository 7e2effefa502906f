id: syn-2603
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1822947436430587, volume: 0.09701336675020884, height: 0.6916611733684905}
- {id: 1, label: HEAD, length: 0.0810972118528692, volume: 0.11340852130325813, height: 0.9081554878048781}
- {id: 2, label: BODY, length: 0.09680057629421963, volume: 0.21083959899749372, height: 0.706354300385109}
- {id: 3, label: ARM_A, length: 0.13524769975841314, volume: 0.09649122807017542,
  height: 0.8146871686108167}
- {id: 4, label: LEG_B, length: 0.25928099639780894, volume: 0.25052213868003337,
  height: 0.28775797373358347}
- {id: 5, label: LEG_A, length: 0.24527877205363052, volume: 0.2317251461988304, height: 0.2875234521575985}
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
