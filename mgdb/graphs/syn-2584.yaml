id: syn-2584
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03586761914300229, volume: 0.0016535758577924764,
  height: 0.5987654320987654}
- {id: 1, label: ARM_B, length: 0.14364225648649034, volume: 0.08908639933856967,
  height: 0.7823045267489712}
- {id: 2, label: LOWBODY, length: 0.07687306587727591, volume: 0.17631252583712279,
  height: 0.7096193415637859}
- {id: 3, label: LEG_B, length: 0.24038110542910776, volume: 0.253513848697809, height: 0.3225207778584685}
- {id: 4, label: LEG_A, length: 0.22974537313646445, volume: 0.21775527077304674,
  height: 0.3025514403292181}
- {id: 5, label: LOWBODY, length: 0.051195195920550995, volume: 0.04402645721372468,
  height: 0.6576131687242798}
- {id: 6, label: BODY, length: 0.01891272120495059, volume: 0.022323274080198432,
  height: 0.8312757201646092}
- {id: 7, label: HEAD, length: 0.06705000844156728, volume: 0.10448532451426211, height: 0.925925925925926}
- {id: 8, label: ARM_A, length: 0.05688221773961218, volume: 0.07523770152955768,
  height: 0.761690983913206}
- {id: 9, label: LOWARM_A, length: 0.07945043662097818, volume: 0.015605622157916497,
  height: 0.618312757201646}
edges:
- [0, 1]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 8]
- [8, 9]
