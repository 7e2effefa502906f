id: syn-4268
topology: ARM+BODY_UPARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 450
nodes:
- {id: 0, label: LEG_B, length: 0.26881761083155015, volume: 0.20092497430626927,
  height: 0.2684444444444444}
- {id: 1, label: LOWARM_A, length: 0.093201103438085, volume: 0.07708119218910585,
  height: 0.5733333333333334}
- {id: 2, label: BODY_UPARM, length: 0.08667171041780927, volume: 0.15557553956834533,
  height: 0.6723809523809524}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11522143722181429, volume: 0.21120246659815003,
  height: 0.88}
- {id: 4, label: LEG_A, length: 0.28538083430998695, volume: 0.24473278520041106,
  height: 0.28757575757575743}
- {id: 5, label: ARM_A, length: 0.15070730378075425, volume: 0.1104830421377184, height: 0.6678787878787878}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
