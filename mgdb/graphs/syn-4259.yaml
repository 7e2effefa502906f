id: syn-4259
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.14405649866244544, volume: 0.08730569948186528,
  height: 0.7744689299186024}
- {id: 1, label: LEG_B, length: 0.23768151311584668, volume: 0.23147668393782386,
  height: 0.2815483603154835}
- {id: 2, label: HEAD_UPARM, length: 0.0758623806481773, volume: 0.14248704663212436,
  height: 0.9171057253249034}
- {id: 3, label: BODY, length: 0.031188330515363114, volume: 0.052720207253886014,
  height: 0.7884322678843226}
- {id: 4, label: LOWBODY, length: 0.07747673803872236, volume: 0.14611398963730568,
  height: 0.6705303828591499}
- {id: 5, label: LEG_A, length: 0.2817089741409924, volume: 0.23704663212435234, height: 0.2766928980860777}
- {id: 6, label: ARM_A, length: 0.122795278212271, volume: 0.1016839378238342, height: 0.6523157208088716}
- {id: 7, label: UNLABELED, length: 0.029230286666181673, volume: 0.0011658031088082903,
  height: 0.5232876712328768}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
