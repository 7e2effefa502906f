id: syn-3977
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4080
nodes:
- {id: 0, label: BODY, length: 0.02283792866123776, volume: 0.020463477435966937,
  height: 0.6882352941176471}
- {id: 1, label: HEAD, length: 0.08254242894129808, volume: 0.10543434069657137, height: 0.7882352941176468}
- {id: 2, label: ARM_B, length: 0.18678685938433223, volume: 0.08429326467000951,
  height: 0.8331550802139037}
- {id: 3, label: BODY_LEGS, length: 0.14589511562562296, volume: 0.37091746849166557,
  height: 0.5232277526395174}
- {id: 4, label: ARM_A, length: 0.17707178579296595, volume: 0.10299498577042962,
  height: 0.7776470588235294}
- {id: 5, label: LEG_B, length: 0.1867118690678338, volume: 0.15408591950128747, height: 0.19424836601307188}
- {id: 6, label: LEG_A, length: 0.19815401252670908, volume: 0.16181054343406967,
  height: 0.18247549019607842}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
