id: syn-1744
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1656844505629603, volume: 0.11369630746043707, height: 0.6056795131845842}
- {id: 1, label: BODY, length: 0.10965917844444735, volume: 0.27891861341371516, height: 0.5887955182072829}
- {id: 2, label: HEAD, length: 0.08204159736025347, volume: 0.1227392614920874, height: 0.8109803921568628}
- {id: 3, label: ARM_A, length: 0.1880743374119574, volume: 0.09542200452147702, height: 0.8519269776876267}
- {id: 4, label: LEG_B, length: 0.23064143901500406, volume: 0.19574227581009795,
  height: 0.2313725490196079}
- {id: 5, label: LEG_A, length: 0.2238989972053774, volume: 0.19348153730218537, height: 0.2352941176470589}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
