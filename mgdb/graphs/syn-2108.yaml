id: syn-2108
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15162518545318854, volume: 0.09698745398542559,
  height: 0.9192612942612942}
- {id: 1, label: LEG_B, length: 0.22761325532000426, volume: 0.23514386597550896,
  height: 0.27731326644370113}
- {id: 2, label: LOWBODY, length: 0.07013413574706172, volume: 0.19968447148974533,
  height: 0.6602564102564102}
- {id: 3, label: BODY, length: 0.018263047603625397, volume: 0.0215611148674029, height: 0.7777777777777778}
- {id: 4, label: LEG_A, length: 0.22307548617555648, volume: 0.2188415596123507, height: 0.282051282051282}
- {id: 5, label: HEAD, length: 0.0806144905040913, volume: 0.12358199984974831, height: 0.9035790598290598}
- {id: 6, label: ARM_A, length: 0.16612585609385058, volume: 0.10134475246037111,
  height: 0.7966200466200466}
- {id: 7, label: UNLABELED, length: 0.03738360579800577, volume: 0.0011268875366238448,
  height: 0.7200854700854699}
- {id: 8, label: UNLABELED, length: 0.025164937304615973, volume: 0.0017278942228232286,
  height: 0.732051282051282}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
- [6, 7]
- [6, 8]
- [7, 8]
