id: syn-4096
topology: ARM+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 420
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.26034492015309274, volume: 0.20898055084192663,
  height: 0.8737041467304624}
- {id: 1, label: LOWBODY, length: 0.10568407805015344, volume: 0.2482704607753557,
  height: 0.6318097876269619}
- {id: 2, label: BODY, length: 0.01488937397248706, volume: 0.01409737632162903, height: 0.7748538011695907}
- {id: 3, label: LEG_B, length: 0.23170645940369916, volume: 0.2106774572510116, height: 0.23866067608044503}
- {id: 4, label: ARM_A, length: 0.16700931397435462, volume: 0.13692729408693383,
  height: 0.6796621182586093}
- {id: 5, label: LEG_A, length: 0.22036585444621293, volume: 0.1810468607231432, height: 0.26200369344413665}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
