id: syn-4269
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.1470742213296327, volume: 0.09263076526668385, height: 0.749090909090909}
- {id: 1, label: BODY, length: 0.03425143521715344, volume: 0.03942282916774027, height: 0.82}
- {id: 2, label: HEAD_UPARM, length: 0.07903818663670101, volume: 0.12793094563256893,
  height: 0.9266666666666667}
- {id: 3, label: LEG_B, length: 0.25268600795008245, volume: 0.1612986343725844, height: 0.24162601626016258}
- {id: 4, label: LOWBODY, length: 0.1299502692148645, volume: 0.30932749291419737,
  height: 0.6466666666666666}
- {id: 5, label: LEG_A, length: 0.24749787926183411, volume: 0.1810100489564545, height: 0.23650793650793647}
- {id: 6, label: ARM_A, length: 0.10950200038973168, volume: 0.08837928368977067,
  height: 0.7096296296296298}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
