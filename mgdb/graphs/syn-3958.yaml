id: syn-3958
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3510
nodes:
- {id: 0, label: LEG_B, length: 0.21503473505983223, volume: 0.14540059347181009,
  height: 0.24064243909078534}
- {id: 1, label: ARM_B, length: 0.14981482553183506, volume: 0.11508192491291447,
  height: 0.6634062140391255}
- {id: 2, label: BODY_LEGS, length: 0.1605199366340016, volume: 0.327054573603406,
  height: 0.6014281077572216}
- {id: 3, label: HEAD_UPARM, length: 0.10303363089665747, volume: 0.16294671655270287,
  height: 0.8917018284106891}
- {id: 4, label: LEG_A, length: 0.24595645699888624, volume: 0.1512062959618114, height: 0.2045872552201666}
- {id: 5, label: ARM_A, length: 0.1256404148787874, volume: 0.09830989549735518, height: 0.6708860759493671}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
