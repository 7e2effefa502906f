id: syn-4531
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_B, length: 0.1736847279198397, volume: 0.08962713037459989, height: 0.7522334723049431}
- {id: 1, label: HEAD, length: 0.09306192634741958, volume: 0.11757072411108227, height: 0.9099804305283757}
- {id: 2, label: BODY_LEGS, length: 0.24448338186966967, volume: 0.5155290250021628,
  height: 0.5343636576513288}
- {id: 3, label: LEG_A, length: 0.14989992874123953, volume: 0.08391729388355394,
  height: 0.11336112765535036}
- {id: 4, label: LEG_B, length: 0.14015115476756293, volume: 0.06722034778094992,
  height: 0.13105022831050225}
- {id: 5, label: ARM_A, length: 0.1987188803542685, volume: 0.1261354788476512, height: 0.7711821410451547}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
