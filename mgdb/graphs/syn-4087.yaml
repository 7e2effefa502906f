id: syn-4087
topology: BODY+BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 240
nodes:
- {id: 0, label: LOWARM_B, length: 0.08228075767725157, volume: 0.06215520411916146,
  height: 0.5724331926863572}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2878854629318668, volume: 0.44244207429201915,
  height: 0.7911392405063291}
- {id: 2, label: BODY, length: 0.03966307909162474, volume: 0.034694127743042785,
  height: 0.5569620253164556}
- {id: 3, label: BODY_LEGS, length: 0.3445419660584521, volume: 0.33652077969841854,
  height: 0.31000937646507254}
- {id: 4, label: LOWARM_A, length: 0.11603463778087217, volume: 0.08005394140002453,
  height: 0.5365141187925998}
- {id: 5, label: LEG_B, length: 0.09517191488968191, volume: 0.02966777001348535,
  height: 0.024932873034138863}
- {id: 6, label: LEG_A, length: 0.03442218157025084, volume: 0.01446610273384823,
  height: 0.08776371308016878}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
