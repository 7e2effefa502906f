id: syn-1879
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.2020900824199072, volume: 0.16567600717048778, height: 0.7179012345679011}
- {id: 1, label: LEG_B, length: 0.24426905299064203, volume: 0.2023775827908293, height: 0.25082125603864713}
- {id: 2, label: BODY, length: 0.07213195435553527, volume: 0.1460515142938013, height: 0.6602777777777776}
- {id: 3, label: HEAD, length: 0.07595360411602546, volume: 0.11803000283045569, height: 0.892549019607843}
- {id: 4, label: ARM_A, length: 0.2024775359092667, volume: 0.1669968864987263, height: 0.7182716049382717}
- {id: 5, label: LEG_A, length: 0.20307777020862333, volume: 0.20086800641569957,
  height: 0.2934472934472933}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
