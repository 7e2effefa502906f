id: syn-4248
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 330
nodes:
- {id: 0, label: HEAD, length: 0.07325324027058278, volume: 0.1167036119441909, height: 0.8934426229508198}
- {id: 1, label: ARM_A, length: 0.1625609010571258, volume: 0.08097535532663973, height: 0.8793911007025761}
- {id: 2, label: ARM_B, length: 0.19065308567686248, volume: 0.11657321684704655,
  height: 0.7683060109289618}
- {id: 3, label: BODY, length: 0.026348956800448128, volume: 0.027122180206024256,
  height: 0.7540983606557377}
- {id: 4, label: LOWBODY, length: 0.09726774693270769, volume: 0.23536315034554703,
  height: 0.5895210543233687}
- {id: 5, label: LEG_A, length: 0.23472326136152255, volume: 0.21150084756813142,
  height: 0.21599878567091685}
- {id: 6, label: LEG_B, length: 0.21519280790075054, volume: 0.21176163776242013,
  height: 0.2410443230115361}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
