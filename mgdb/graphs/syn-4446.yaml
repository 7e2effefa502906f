id: syn-4446
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:3000
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 3000
nodes:
- {id: 0, label: LEG_B, length: 0.2239270144907257, volume: 0.16961085509472604, height: 0.21937321937321932}
- {id: 1, label: BODY, length: 0.12739350668567498, volume: 0.35906298003072196, height: 0.6283760683760683}
- {id: 2, label: ARM_B, length: 0.18113883171743594, volume: 0.09907834101382489,
  height: 0.8177655677655676}
- {id: 3, label: LEG_A, length: 0.22418796408684458, volume: 0.16116231438812081,
  height: 0.22003068156914304}
- {id: 4, label: HEAD, length: 0.08273510637831506, volume: 0.12135176651305682, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.16061757664100376, volume: 0.0897337429595494, height: 0.7329059829059829}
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
