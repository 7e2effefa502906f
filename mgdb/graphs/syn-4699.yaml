id: syn-4699
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 825
nodes:
- {id: 0, label: UNLABELED, length: 0.027576942268189842, volume: 0.007304116865869854,
  height: 0.8692592592592592}
- {id: 1, label: ARM_B, length: 0.1044591594971069, volume: 0.031798731001918254,
  height: 0.90906432748538}
- {id: 2, label: HEAD, length: 0.0797721784451453, volume: 0.10661059465840343, height: 0.8363425925925926}
- {id: 3, label: ARM_A, length: 0.06691782694588812, volume: 0.07680389552899514,
  height: 0.793672839506173}
- {id: 4, label: LEG_A, length: 0.21302702780831373, volume: 0.16283016083812896,
  height: 0.20232558139534879}
- {id: 5, label: UNLABELED, length: 0.03125725467661956, volume: 0.0061236535340121,
  height: 0.8759259259259259}
- {id: 6, label: BODY_LEGS, length: 0.1289088055221978, volume: 0.35531946288918403,
  height: 0.5728835978835979}
- {id: 7, label: LEG_B, length: 0.198876814075628, volume: 0.16216615021395897, height: 0.2067183462532299}
- {id: 8, label: ARM_A, length: 0.14920399076091076, volume: 0.0910432344695293, height: 0.7847883597883594}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 6]
- [4, 7]
- [6, 7]
- [6, 8]
