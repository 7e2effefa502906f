id: syn-4359
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.13943057318674673, volume: 0.10223001753946379,
  height: 0.7739130434782605}
- {id: 1, label: BODY, length: 0.023418560834262678, volume: 0.023427712352793784,
  height: 0.7927083333333332}
- {id: 2, label: HEAD, length: 0.09471240228038884, volume: 0.10799298421448258, height: 0.9062499999999999}
- {id: 3, label: LEG_B, length: 0.1982882675407442, volume: 0.12340265597594588, height: 0.19460784313725488}
- {id: 4, label: BODY_LEGS, length: 0.18126306928481095, volume: 0.40729140566274113,
  height: 0.5874999999999999}
- {id: 5, label: ARM_A, length: 0.1614378983698363, volume: 0.10974693059383614, height: 0.7460144927536231}
- {id: 6, label: LEG_A, length: 0.20144922850321031, volume: 0.12590829366073666,
  height: 0.20126262626262625}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
