id: syn-4461
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.1762914620864549, volume: 0.10586176727909011, height: 0.6234817813765181}
- {id: 1, label: LEG_B, length: 0.1992121094875462, volume: 0.18635170603674542, height: 0.2314439946018893}
- {id: 2, label: HEAD, length: 0.0909205534354346, volume: 0.11948506436695414, height: 0.9030214424951267}
- {id: 3, label: BODY, length: 0.03823351849352787, volume: 0.027246594175728035,
  height: 0.7567251461988304}
- {id: 4, label: LOWBODY, length: 0.1289578614436766, volume: 0.28096487939007625,
  height: 0.5701754385964912}
- {id: 5, label: LEG_A, length: 0.1964589652964494, volume: 0.18622672165979254, height: 0.2105263157894737}
- {id: 6, label: ARM_A, length: 0.1699255297569105, volume: 0.09386326709161355, height: 0.6137808288838038}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
