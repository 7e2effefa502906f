id: syn-0093
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 1
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2565630006995554, volume: 0.22043504901960784,
  height: 0.9008838383838385}
- {id: 1, label: LEG_B, length: 0.248278222263588, volume: 0.241421568627451, height: 0.27365136876006435}
- {id: 2, label: BODY, length: 0.0944409330523026, volume: 0.22503063725490197, height: 0.6947167755991286}
- {id: 3, label: ARM_A, length: 0.1461812019648077, volume: 0.09160539215686275, height: 0.9094202898550725}
- {id: 4, label: LEG_A, length: 0.25453664201974635, volume: 0.2215073529411765, height: 0.27283249158249157}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
