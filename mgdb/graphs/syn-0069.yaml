id: syn-0069
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17440883918308975, volume: 0.08892014377246445,
  height: 0.5756696428571431}
- {id: 1, label: HEAD, length: 0.08054513607249765, volume: 0.10986091576808876, height: 0.7799107142857143}
- {id: 2, label: BODY, length: 0.09336672213399876, volume: 0.2161275199249883, height: 0.569921875}
- {id: 3, label: ARM_A, length: 0.18471849706755145, volume: 0.10501640881387717,
  height: 0.845905172413793}
- {id: 4, label: LEG_B, length: 0.22604186935704937, volume: 0.24456946397874668,
  height: 0.2375}
- {id: 5, label: LEG_A, length: 0.24091893618581303, volume: 0.23550554774183466,
  height: 0.23244047619047625}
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
