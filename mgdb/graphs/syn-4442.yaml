id: syn-4442
topology: ARM*2+BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.14774444272730639, volume: 0.11082154380739635,
  height: 0.5789865871833085}
- {id: 1, label: LEG_B, length: 0.256495399633922, volume: 0.2541573591461901, height: 0.2788362132624427}
- {id: 2, label: LOWBODY, length: 0.0637774385154036, volume: 0.12980888557954826,
  height: 0.6381299332119005}
- {id: 3, label: LOWBODY, length: 0.023138050154526687, volume: 0.019607843137254898,
  height: 0.7295081967213115}
- {id: 4, label: LEG_A, length: 0.2449210003891722, volume: 0.23318441300570858, height: 0.27292046144505155}
- {id: 5, label: BODY, length: 0.11632488030974718, volume: 0.16753536857781084, height: 0.8770491803278689}
- {id: 6, label: ARM_A, length: 0.14759878826992193, volume: 0.08488458674609083,
  height: 0.6110283159463485}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
