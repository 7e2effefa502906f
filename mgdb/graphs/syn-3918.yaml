id: syn-3918
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2430
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2430
nodes:
- {id: 0, label: LEG_A, length: 0.22293898261580153, volume: 0.2540279269602578, height: 0.2936147186147185}
- {id: 1, label: LEG_B, length: 0.2168241425948459, volume: 0.2289205155746509, height: 0.3487773487773488}
- {id: 2, label: LOWBODY, length: 0.09919346588218378, volume: 0.22556390977443608,
  height: 0.7284313725490198}
- {id: 3, label: ARM_A, length: 0.1628240770510529, volume: 0.08861439312567132, height: 0.7282857142857142}
- {id: 4, label: HEAD, length: 0.07345607054049005, volume: 0.11600429645542427, height: 0.9339285714285716}
- {id: 5, label: BODY, length: 0.02320198802165634, volume: 0.02671858216970999, height: 0.8517857142857144}
- {id: 6, label: ARM_B, length: 0.16798610423729549, volume: 0.05061761546723952,
  height: 0.7214285714285715}
- {id: 7, label: UNLABELED, length: 0.0335751690566741, volume: 0.009532760472610096,
  height: 0.8428571428571429}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
