id: syn-1710
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.024109541173658613, volume: 0.0013106159895150719,
  height: 0.6195175438596491}
- {id: 1, label: ARM_B, length: 0.15290171786444084, volume: 0.09436435124508519,
  height: 0.7668940870695257}
- {id: 2, label: LEG_B, length: 0.2469885305211044, volume: 0.24237034263246585, height: 0.25995979532163743}
- {id: 3, label: LOWBODY, length: 0.07422052160425446, volume: 0.18704362478936526,
  height: 0.6770833333333334}
- {id: 4, label: LEG_A, length: 0.252440855404219, volume: 0.24985957685826624, height: 0.27752892870474055}
- {id: 5, label: BODY, length: 0.01938171925472897, volume: 0.02967609061973413, height: 0.7789473684210526}
- {id: 6, label: HEAD, length: 0.08340601727083831, volume: 0.12104474817449916, height: 0.894736842105263}
- {id: 7, label: ARM_A, length: 0.1465510969067555, volume: 0.07433064969106909, height: 0.6942105263157894}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
