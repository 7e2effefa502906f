id: syn-4089
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 300
nodes:
- {id: 0, label: LEG_B, length: 0.17089046006060987, volume: 0.06184920336218793,
  height: 0.16785910842047327}
- {id: 1, label: BODY_LEGS, length: 0.15123557072474159, volume: 0.26521139129343874,
  height: 0.4177215189873418}
- {id: 2, label: ARM_A, length: 0.18232173185169662, volume: 0.1149165725755865, height: 0.7027848101265822}
- {id: 3, label: LEG_A, length: 0.16783162647343278, volume: 0.06611466566302848,
  height: 0.1241480038948393}
- {id: 4, label: BODY, length: 0.11471891564738361, volume: 0.21114038389160708, height: 0.6708860759493671}
- {id: 5, label: HEAD_UPARM, length: 0.1239231812766674, volume: 0.18052941914439846,
  height: 0.8924050632911393}
- {id: 6, label: LOWARM_A, length: 0.08907851396546816, volume: 0.10023836406975287,
  height: 0.5917721518987342}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
