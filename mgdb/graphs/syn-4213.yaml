id: syn-4213
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 150
nodes:
- {id: 0, label: HEAD, length: 0.07634950013228378, volume: 0.11106424855897652, height: 0.2893811533052039}
- {id: 1, label: ARM_A, length: 0.17669424947033135, volume: 0.07310558132995923,
  height: 0.15963431786216598}
- {id: 2, label: BODY, length: 0.03985325758483461, volume: 0.06635737382257838, height: 0.3911995177817963}
- {id: 3, label: ARM_B, length: 0.18533009889006774, volume: 0.11190777449739914,
  height: 0.2869198312236287}
- {id: 4, label: LOWBODY, length: 0.05088091768608745, volume: 0.10965837199493884,
  height: 0.48101265822784817}
- {id: 5, label: BODY_LEGS, length: 0.26818365950884226, volume: 0.34331505693800085,
  height: 0.7807965421426366}
- {id: 6, label: LEG_A, length: 0.2027083167275529, volume: 0.18459159285814705, height: 0.33544303797468356}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
