id: syn-4450
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.1716294835517179, volume: 0.12214017673405157, height: 0.7023577763357127}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.12164068046090264, volume: 0.19912843481418716,
  height: 0.8930348258706466}
- {id: 2, label: LEG_B, length: 0.1673377317335767, volume: 0.07045151918653916, height: 0.14714887102946805}
- {id: 3, label: BODY, length: 0.05494484538369549, volume: 0.11754024936448372, height: 0.6784825870646766}
- {id: 4, label: BODY_LEGS, length: 0.1250753448470604, volume: 0.23326473792519067,
  height: 0.47761194029850734}
- {id: 5, label: ARM_A, length: 0.042747833128887504, volume: 0.06948311342452487,
  height: 0.7620232172470978}
- {id: 6, label: LOWARM_A, length: 0.14785870493885428, volume: 0.11645079288221766,
  height: 0.6571687019448214}
- {id: 7, label: LEG_A, length: 0.16876537595530508, volume: 0.07154097566880523,
  height: 0.1477229238423268}
edges:
- [0, 1]
- [0, 5]
- [1, 5]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
