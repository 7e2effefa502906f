id: syn-3903
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1860
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1860
nodes:
- {id: 0, label: ARM_B, length: 0.16474224681446928, volume: 0.0880192333377855, height: 0.8490740740740741}
- {id: 1, label: HEAD, length: 0.09233468526609048, volume: 0.11526646186723656, height: 0.8062499999999999}
- {id: 2, label: BODY, length: 0.014617420006938438, volume: 0.01375717911045813,
  height: 0.7}
- {id: 3, label: BODY_LEGS, length: 0.15455480467391153, volume: 0.37919059703486047,
  height: 0.5375000000000001}
- {id: 4, label: ARM_A, length: 0.18898176608239475, volume: 0.10351275544276746,
  height: 0.8370689655172413}
- {id: 5, label: LEG_B, length: 0.19374530890543665, volume: 0.1503940162949112, height: 0.19374999999999998}
- {id: 6, label: LEG_A, length: 0.19102376825075898, volume: 0.14985975691198078,
  height: 0.19999999999999998}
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
