id: syn-3764
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 420
nodes:
- {id: 0, label: LEG_B, length: 0.19907086265342244, volume: 0.1265348326224635, height: 0.22297297297297294}
- {id: 1, label: BODY_LEGS, length: 0.20595428966011362, volume: 0.40868553702985655,
  height: 0.6088070829450141}
- {id: 2, label: ARM_B, length: 0.1336074053748167, volume: 0.11154194132092543, height: 0.7158187599364071}
- {id: 3, label: LEG_A, length: 0.2259095956303591, volume: 0.136874757658007, height: 0.2035217035217035}
- {id: 4, label: HEAD, length: 0.08424320880240507, volume: 0.1119296885097583, height: 0.9173596673596675}
- {id: 5, label: ARM_A, length: 0.15121463787888315, volume: 0.10443324285898928,
  height: 0.7402027027027026}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
