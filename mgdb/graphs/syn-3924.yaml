id: syn-3924
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2610
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2610
nodes:
- {id: 0, label: LEG_B, length: 0.25079473084285536, volume: 0.26161766698279365,
  height: 0.3260869565217391}
- {id: 1, label: LEG_A, length: 0.23408680663208162, volume: 0.24806936729440457,
  height: 0.39035087719298256}
- {id: 2, label: LOWBODY, length: 0.05446016647139957, volume: 0.13995393578105947,
  height: 0.7239057239057237}
- {id: 3, label: BODY, length: 0.014455917058746102, volume: 0.014090231675924672,
  height: 0.7878787878787878}
- {id: 4, label: ARM_A, length: 0.18758477077899738, volume: 0.10757349952580951,
  height: 0.7209188660801562}
- {id: 5, label: ARM_B, length: 0.16247925183290546, volume: 0.09958000270965993,
  height: 0.771043771043771}
- {id: 6, label: HEAD, length: 0.09613835638301438, volume: 0.1291152960303482, height: 0.8958333333333331}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
