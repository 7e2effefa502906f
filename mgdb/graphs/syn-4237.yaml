id: syn-4237
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 870
nodes:
- {id: 0, label: LEG_B, length: 0.2218145362297658, volume: 0.16916570549788543, height: 0.23657766293425206}
- {id: 1, label: ARM_B, length: 0.15080529112262703, volume: 0.10893246187363834,
  height: 0.7098765432098766}
- {id: 2, label: LOWBODY, length: 0.1221034567927036, volume: 0.3203895937459951,
  height: 0.6296296296296294}
- {id: 3, label: LEG_A, length: 0.23152511948728016, volume: 0.1630142252979623, height: 0.2648148148148148}
- {id: 4, label: BODY, length: 0.018551773098953308, volume: 0.016660258874791747,
  height: 0.7839506172839505}
- {id: 5, label: HEAD, length: 0.09043359913244624, volume: 0.11098295527361271, height: 0.9012345679012345}
- {id: 6, label: ARM_A, length: 0.16476622413622383, volume: 0.1108547994361143, height: 0.6534695615155385}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
