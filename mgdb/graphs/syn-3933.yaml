id: syn-3933
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2760
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2760
nodes:
- {id: 0, label: BODY_LEGS, length: 0.3539894578083267, volume: 0.22193753050268422,
  height: 0.23529411764705882}
- {id: 1, label: BODY_LEGS, length: 0.18736319748742117, volume: 0.4520497803806735,
  height: 0.7330803289057559}
- {id: 2, label: BODY, length: 0.023658382965584715, volume: 0.02367008296730112,
  height: 0.9166666666666666}
- {id: 3, label: ARM_A, length: 0.19219607275043038, volume: 0.09919472913616398,
  height: 0.7864923747276686}
- {id: 4, label: ARM_B, length: 0.15486460608796837, volume: 0.0923621278672523, height: 0.7352941176470588}
- {id: 5, label: HEAD, length: 0.08792828290026877, volume: 0.11078574914592483, height: 0.9593837535014004}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
