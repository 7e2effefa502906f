id: syn-4490
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2535
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2535
nodes:
- {id: 0, label: BODY, length: 0.07600662898180542, volume: 0.1977894643016312, height: 0.6736214605067063}
- {id: 1, label: LEG_A, length: 0.24838627150575038, volume: 0.21401194402353152,
  height: 0.29378774805867125}
- {id: 2, label: LEG_B, length: 0.2297801122492402, volume: 0.2196274177734201, height: 0.29951262738147977}
- {id: 3, label: ARM_A, length: 0.2017420066684833, volume: 0.11498351011676619, height: 0.730054644808743}
- {id: 4, label: ARM_B, length: 0.13611526884791722, volume: 0.10045458597022908,
  height: 0.6593806921675773}
- {id: 5, label: HEAD, length: 0.10796971174680335, volume: 0.15313307781442198, height: 0.8896174863387978}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
