id: syn-4577
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_B, length: 0.15631679883325028, volume: 0.10826755297050271,
  height: 0.7955555555555556}
- {id: 1, label: LEG_B, length: 0.20374960342272588, volume: 0.12854175321977568,
  height: 0.19388888888888892}
- {id: 2, label: BODY_LEGS, length: 0.17864614775703255, volume: 0.39351890319900296,
  height: 0.5996934865900383}
- {id: 3, label: UNLABELED, length: 0.01407640054345723, volume: 0.005484004985459078,
  height: 0.7999999999999999}
- {id: 4, label: HEAD, length: 0.0847272318587315, volume: 0.1434150394682177, height: 0.9066666666666666}
- {id: 5, label: LEG_A, length: 0.1913696828395461, volume: 0.12671375155795597, height: 0.20725925925925928}
- {id: 6, label: ARM_A, length: 0.14387808936089708, volume: 0.09339426672206066,
  height: 0.7140740740740741}
- {id: 7, label: UNLABELED, length: 0.027236045384359437, volume: 0.0006647278770253428,
  height: 0.5744444444444444}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
