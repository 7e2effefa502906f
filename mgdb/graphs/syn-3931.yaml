id: syn-3931
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2820
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2820
nodes:
- {id: 0, label: LEG_B, length: 0.241294176957118, volume: 0.22080545385683628, height: 0.33619391749473043}
- {id: 1, label: LEG_A, length: 0.24009408060818835, volume: 0.240752430248706, height: 0.33563020384725806}
- {id: 2, label: BODY, length: 0.0781011026015789, volume: 0.19732357025628078, height: 0.7979681069958847}
- {id: 3, label: ARM_B, length: 0.16753396347435476, volume: 0.10011362201742204,
  height: 0.7261659807956103}
- {id: 4, label: ARM_A, length: 0.1825815582752921, volume: 0.10061860876152003, height: 0.7112068965517239}
- {id: 5, label: HEAD, length: 0.09039511808346792, volume: 0.14038631485923495, height: 0.9418402777777778}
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
