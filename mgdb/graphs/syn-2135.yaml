id: syn-2135
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19047606277678372, volume: 0.10187708144111414,
  height: 0.6735641891891891}
- {id: 1, label: HEAD, length: 0.07723302936375524, volume: 0.1222373599757796, height: 0.9054054054054054}
- {id: 2, label: UNLABELED, length: 0.016936448036356563, volume: 0.009915228580078716,
  height: 0.7957957957957958}
- {id: 3, label: BODY, length: 0.05969979998811495, volume: 0.13495307296397216, height: 0.6966966966966966}
- {id: 4, label: ARM_A, length: 0.17620506154419488, volume: 0.10990009082652134,
  height: 0.8643018018018019}
- {id: 5, label: BODY_LEGS, length: 0.2695267017996316, volume: 0.3093399939448986,
  height: 0.2874933757286698}
- {id: 6, label: LEG_A, length: 0.20992289649116294, volume: 0.2117771722676355, height: 0.4487908961593173}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
