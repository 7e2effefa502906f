id: syn-4374
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1110
nodes:
- {id: 0, label: ARM_A, length: 0.16346530626888026, volume: 0.1055726312976079, height: 0.6424010217113666}
- {id: 1, label: LOWBODY, length: 0.07287496802880856, volume: 0.18455165040759053,
  height: 0.6234567901234569}
- {id: 2, label: LEG_A, length: 0.24445050464196036, volume: 0.24709341173326205,
  height: 0.24875229839768845}
- {id: 3, label: BODY, length: 0.01237457764835609, volume: 0.013630896699184818,
  height: 0.7283950617283951}
- {id: 4, label: HEAD, length: 0.08407724816292314, volume: 0.11987170920753708, height: 0.8395061728395061}
- {id: 5, label: LEG_B, length: 0.26141842009186356, volume: 0.24923159160764397,
  height: 0.2494331065759637}
- {id: 6, label: ARM_B, length: 0.1613389751572082, volume: 0.08004810904717359, height: 0.862298195631529}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
