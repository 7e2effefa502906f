id: syn-4423
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2310
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2310
nodes:
- {id: 0, label: LEG_A, length: 0.22003224891731182, volume: 0.15386558868115208,
  height: 0.19763374485596708}
- {id: 1, label: BODY_LEGS, length: 0.12553976194633504, volume: 0.3527033855482567,
  height: 0.5922633744855967}
- {id: 2, label: LEG_B, length: 0.1936891451591776, volume: 0.15361293582617486, height: 0.21065509954398845}
- {id: 3, label: BODY, length: 0.018955363060308948, volume: 0.014906518443658414,
  height: 0.7608024691358025}
- {id: 4, label: ARM_A, length: 0.1622501818005688, volume: 0.08160687215765539, height: 0.8789682539682538}
- {id: 5, label: LOWBODY, length: 0.052388250741665754, volume: 0.04017180394138454,
  height: 0.7333333333333335}
- {id: 6, label: HEAD, length: 0.06429544821337091, volume: 0.10320869125821122, height: 0.8637226970560303}
- {id: 7, label: ARM_B, length: 0.0922073091042446, volume: 0.08362809499747348, height: 0.779593318809005}
- {id: 8, label: LOWARM_A, length: 0.07064229105701646, volume: 0.01629610914603335,
  height: 0.7796771130104465}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
