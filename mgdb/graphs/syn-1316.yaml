id: syn-1316
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2476311010317083, volume: 0.24755965292841647, height: 0.2411873840445269}
- {id: 1, label: ARM_B, length: 0.16211883429813145, volume: 0.0938177874186551, height: 0.8413299663299662}
- {id: 2, label: BODY, length: 0.0877252381870694, volume: 0.20227765726681127, height: 0.6029411764705883}
- {id: 3, label: LEG_A, length: 0.25208647332618417, volume: 0.23793383947939262,
  height: 0.2663352272727273}
- {id: 4, label: HEAD, length: 0.08264426841354976, volume: 0.12161062906724511, height: 0.8004261363636364}
- {id: 5, label: ARM_A, length: 0.16779408474335683, volume: 0.0968004338394794, height: 0.842476489028213}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
