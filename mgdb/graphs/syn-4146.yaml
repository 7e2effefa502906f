id: syn-4146
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.18226691635540046, volume: 0.11237741849986747,
  height: 0.8045318045318045}
- {id: 1, label: BODY_LEGS, length: 0.1320509885760971, volume: 0.3560826928173867,
  height: 0.6152402402402403}
- {id: 2, label: BODY, length: 0.01754309862824753, volume: 0.024913861648555528,
  height: 0.7987987987987987}
- {id: 3, label: HEAD, length: 0.0696343815388946, volume: 0.11595547309833024, height: 0.9118404118404118}
- {id: 4, label: LEG_B, length: 0.2019976683540982, volume: 0.15743440233236153, height: 0.22242512783053323}
- {id: 5, label: LEG_A, length: 0.21519682058330086, volume: 0.14723032069970846,
  height: 0.22936449963476993}
- {id: 6, label: ARM_A, length: 0.18131012596396132, volume: 0.08600583090379008,
  height: 0.9305434466724789}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
