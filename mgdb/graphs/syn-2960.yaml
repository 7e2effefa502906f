id: syn-2960
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15871310935457705, volume: 0.09238385376999239,
  height: 0.6175130208333334}
- {id: 1, label: BODY, length: 0.07134306614550506, volume: 0.1885757806549886, height: 0.5729166666666666}
- {id: 2, label: UNLABELED, length: 0.010500347370772744, volume: 0.007692307692307693,
  height: 0.6666666666666667}
- {id: 3, label: HEAD, length: 0.07949613578474955, volume: 0.12010662604722012, height: 0.7604166666666666}
- {id: 4, label: ARM_A, length: 0.16596539159903792, volume: 0.09718202589489719,
  height: 0.7954545454545455}
- {id: 5, label: LEG_B, length: 0.24155126640645058, volume: 0.2460776846915461, height: 0.23080065359477123}
- {id: 6, label: LEG_A, length: 0.2231770116113554, volume: 0.2447829398324448, height: 0.23666666666666666}
- {id: 7, label: UNLABELED, length: 0.049253671727551754, volume: 0.003198781416603199,
  height: 0.9791666666666666}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [4, 7]
- [5, 6]
