id: syn-4176
topology: ARM_C+BODY+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1110
nodes:
- {id: 0, label: LEG_A, length: 0.2359052133034136, volume: 0.16100333621648338, height: 0.23192111029948867}
- {id: 1, label: ARM_C, length: 0.2761644371083247, volume: 0.19745459038675398, height: 0.6447216447216446}
- {id: 2, label: LEG_B, length: 0.2186355042165877, volume: 0.17150623996045963, height: 0.21767713659605548}
- {id: 3, label: LOWBODY, length: 0.1306372509729059, volume: 0.2736933152106759,
  height: 0.595023595023595}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.12098403623104138, volume: 0.1847275423205239,
  height: 0.8851351351351351}
- {id: 5, label: BODY, length: 0.01767355816772669, volume: 0.011614975905103176,
  height: 0.755255255255255}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 5]
- [4, 5]
