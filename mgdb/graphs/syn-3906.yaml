id: syn-3906
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1950
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1950
nodes:
- {id: 0, label: UNLABELED, length: 0.02881859389067615, volume: 0.0014311735623211033,
  height: 0.9853658536585365}
- {id: 1, label: HEAD, length: 0.08299055746279732, volume: 0.12217017954722874, height: 0.75}
- {id: 2, label: ARM_B, length: 0.17011620234122105, volume: 0.08222742648972158,
  height: 0.8170731707317073}
- {id: 3, label: BODY, length: 0.015246502048903652, volume: 0.01964610981004424,
  height: 0.6449864498644986}
- {id: 4, label: ARM_A, length: 0.1852593998389356, volume: 0.11488420504813947, height: 0.7986353077816493}
- {id: 5, label: BODY_LEGS, length: 0.16457388117889168, volume: 0.4504293520686964,
  height: 0.46951219512195125}
- {id: 6, label: LEG_A, length: 0.18214142185557622, volume: 0.10577673692427791,
  height: 0.12837660634670872}
- {id: 7, label: LEG_B, length: 0.1708534413829983, volume: 0.10343481654957065, height: 0.13978494623655915}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
