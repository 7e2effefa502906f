id: syn-4305
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 180
nodes:
- {id: 0, label: LEG_A, length: 0.2529969340818821, volume: 0.24960463890353193, height: 0.2715506715506715}
- {id: 1, label: LOWBODY, length: 0.06088794868429933, volume: 0.13112809699525568,
  height: 0.6682051282051281}
- {id: 2, label: ARM_A, length: 0.13871144329548613, volume: 0.08921982076963628,
  height: 0.640802675585284}
- {id: 3, label: LEG_B, length: 0.2583122532466222, volume: 0.26199261992619927, height: 0.2833333333333334}
- {id: 4, label: BODY, length: 0.019334436321451823, volume: 0.01528729573010016,
  height: 0.7615384615384615}
- {id: 5, label: HEAD, length: 0.08847055632192155, volume: 0.14272535582498685, height: 0.8923076923076922}
- {id: 6, label: ARM_B, length: 0.1812864280483367, volume: 0.11004217185028994, height: 0.6981432360742705}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
