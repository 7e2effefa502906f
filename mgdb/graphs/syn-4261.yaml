id: syn-4261
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.13809667352793467, volume: 0.119605583301319, height: 0.6471460340993329}
- {id: 1, label: LEG_B, length: 0.2523428373837925, volume: 0.22883851965680627, height: 0.3267605633802817}
- {id: 2, label: BODY, length: 0.08332541156306392, volume: 0.12280701754385966, height: 0.6630552546045505}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.12125935231529432, volume: 0.23306441285695992,
  height: 0.8864954432477218}
- {id: 4, label: LEG_A, length: 0.2853702562661339, volume: 0.21308746318350624, height: 0.2704225352112675}
- {id: 5, label: ARM_A, length: 0.11960546894378075, volume: 0.08259700345754899,
  height: 0.68019884009942}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
