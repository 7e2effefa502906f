id: syn-2935
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.174464773238836, volume: 0.1035813522692189, height: 0.8460219478737996}
- {id: 1, label: LEG_B, length: 0.20873918040430672, volume: 0.2426674899660389, height: 0.4799606369654679}
- {id: 2, label: BODY, length: 0.07344935517452421, volume: 0.157919110836678, height: 0.6977880658436214}
- {id: 3, label: HEAD, length: 0.12950897337084596, volume: 0.1381599259030565, height: 0.9320987654320987}
- {id: 4, label: ARM_A, length: 0.17482870852414573, volume: 0.09825563445507873,
  height: 0.8467078189300412}
- {id: 5, label: LEG_A, length: 0.23900900928734123, volume: 0.259416486569929, height: 0.27447783212982374}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
