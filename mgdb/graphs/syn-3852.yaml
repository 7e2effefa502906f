id: syn-3852
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 330
nodes:
- {id: 0, label: LOWBODY, length: 0.13235578729245695, volume: 0.33285017788904997,
  height: 0.6758901758901759}
- {id: 1, label: LEG_A, length: 0.23354633682675877, volume: 0.16721570694426144,
  height: 0.25763568446495266}
- {id: 2, label: LEG_B, length: 0.18804181251656396, volume: 0.1835551456054816, height: 0.3633115874495184}
- {id: 3, label: BODY, length: 0.017933674954394893, volume: 0.02253261299248913,
  height: 0.8378378378378378}
- {id: 4, label: ARM_A, length: 0.16820848292991517, volume: 0.07787587297404137,
  height: 0.7600485100485102}
- {id: 5, label: ARM_B, length: 0.18216315512239223, volume: 0.1076558176307814, height: 0.786036036036036}
- {id: 6, label: HEAD, length: 0.07775075035751808, volume: 0.10831466596389511, height: 0.9350600600600601}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
