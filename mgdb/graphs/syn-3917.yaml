id: syn-3917
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2400
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2400
nodes:
- {id: 0, label: LEG_A, length: 0.25777436515484176, volume: 0.24337479718766902,
  height: 0.27603499786598373}
- {id: 1, label: ARM_A, length: 0.14113635763910315, volume: 0.08518117901568416,
  height: 0.7168160478019634}
- {id: 2, label: BODY, length: 0.0861156783035789, volume: 0.2005137912385073, height: 0.6830985915492956}
- {id: 3, label: LEG_B, length: 0.23492453697827695, volume: 0.22133585722011898,
  height: 0.3029342723004695}
- {id: 4, label: UNLABELED, length: 0.015336194113670602, volume: 0.008788534342888047,
  height: 0.8012519561815337}
- {id: 5, label: HEAD, length: 0.08819875925636195, volume: 0.13372093023255813, height: 0.9084507042253522}
- {id: 6, label: ARM_B, length: 0.17651410855416652, volume: 0.10708491076257437,
  height: 0.7401651287032541}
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
