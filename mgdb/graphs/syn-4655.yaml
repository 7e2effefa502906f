id: syn-4655
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 645
nodes:
- {id: 0, label: LEG_B, length: 0.04377907744758089, volume: 0.021518054532056005,
  height: 0.048154093097913325}
- {id: 1, label: LEG_A, length: 0.041328330594669234, volume: 0.019528371407516582,
  height: 0.033707865168539325}
- {id: 2, label: BODY_LEGS, length: 0.3754841511230319, volume: 0.6344141488577746,
  height: 0.4158492360739552}
- {id: 3, label: ARM_B, length: 0.21793627586036793, volume: 0.10994841562269712,
  height: 0.6954942685279762}
- {id: 4, label: HEAD, length: 0.08380497787798481, volume: 0.10891672807663964, height: 0.8932584269662921}
- {id: 5, label: BODY, length: 0.027426470581461172, volume: 0.031171702284450997,
  height: 0.7970037453183519}
- {id: 6, label: ARM_A, length: 0.21024071651490414, volume: 0.07450257921886515,
  height: 0.9209971910112358}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
