id: syn-0978
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1539260696652, volume: 0.11653909004902381, height: 0.6475435323383084}
- {id: 1, label: LEG_B, length: 0.26404507079622175, volume: 0.24692526017029323,
  height: 0.27398720682302774}
- {id: 2, label: BODY, length: 0.0755479225772814, volume: 0.14483529715317794, height: 0.6505863539445629}
- {id: 3, label: LEG_A, length: 0.2466777677916802, volume: 0.23540036122817576, height: 0.2878464818763325}
- {id: 4, label: HEAD, length: 0.08126316256848216, volume: 0.14225509589747998, height: 0.8873600746268655}
- {id: 5, label: ARM_A, length: 0.17854000660113453, volume: 0.11404489550184913,
  height: 0.6394278606965174}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
