id: syn-4028
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1290
nodes:
- {id: 0, label: LEG_B, length: 0.20379270340958602, volume: 0.23262684649967885,
  height: 0.35713062831706893}
- {id: 1, label: ARM_A, length: 0.14890303786888046, volume: 0.0737315350032113, height: 0.8728813559322033}
- {id: 2, label: BODY, length: 0.029841275873901823, volume: 0.04380218368657675,
  height: 0.771186440677966}
- {id: 3, label: HEAD, length: 0.06067531445532324, volume: 0.10995504174694924, height: 0.8782742681047766}
- {id: 4, label: LOWBODY, length: 0.021212787347529943, volume: 0.021323057161207446,
  height: 0.4929378531073447}
- {id: 5, label: LOWBODY, length: 0.05068750881241651, volume: 0.08888888888888888,
  height: 0.5919648462021344}
- {id: 6, label: LOWBODY, length: 0.02449441697071734, volume: 0.04560051380860629,
  height: 0.6949152542372882}
- {id: 7, label: LEG_A, length: 0.20847540468114167, volume: 0.21785484906872188,
  height: 0.27683615819209034}
- {id: 8, label: LOWARM_A, length: 0.08292554749895563, volume: 0.05716120745022479,
  height: 0.5376647834274952}
- {id: 9, label: ARM_A, length: 0.05904211991137567, volume: 0.0657675016056519, height: 0.7423728813559322}
- {id: 10, label: LOWBODY, length: 0.05151309151726806, volume: 0.029287090558766857,
  height: 0.6434400502197113}
- {id: 11, label: UNLABELED, length: 0.0249264517067668, volume: 0.0026974951830443157,
  height: 0.6813559322033899}
- {id: 12, label: ARM_B, length: 0.03351033994613678, volume: 0.011303789338471417,
  height: 0.6685499058380413}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 6]
- [2, 9]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 10]
- [6, 9]
- [6, 10]
- [7, 8]
- [8, 10]
- [8, 12]
- [9, 11]
- [9, 12]
- [10, 12]
- [11, 12]
