id: syn-4497
topology: ARM*2+BODY_LEGS+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3795
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3795
nodes:
- {id: 0, label: LEG_B, length: 0.18161568207428616, volume: 0.19053946319425993,
  height: 0.24999999999999997}
- {id: 1, label: BODY_LEGS, length: 0.09611910509171274, volume: 0.26477101603330677,
  height: 0.5712250712250712}
- {id: 2, label: LEG_A, length: 0.21784249644751894, volume: 0.20657276995305165,
  height: 0.2032967032967033}
- {id: 3, label: ARM_B, length: 0.13447713243555884, volume: 0.09584551333156172,
  height: 0.7892385392385389}
- {id: 4, label: HEAD, length: 0.09600508453960194, volume: 0.11037292940030119, height: 0.8069381598793361}
- {id: 5, label: ARM_A, length: 0.19830607249475485, volume: 0.10558951191425282,
  height: 0.8345352564102563}
- {id: 6, label: HEAD, length: 0.028784644353644726, volume: 0.011692798299229338,
  height: 0.8982905982905982}
- {id: 7, label: LOWARM_A, length: 0.04684978256292194, volume: 0.014615997874036675,
  height: 0.9255189255189256}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
