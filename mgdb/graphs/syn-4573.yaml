id: syn-4573
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 915
nodes:
- {id: 0, label: BODY_ARM, length: 0.12272433688692616, volume: 0.10478073328540619,
  height: 0.6484848484848486}
- {id: 1, label: BODY_LEGS, length: 0.47042728310238896, volume: 0.49613587347232213,
  height: 0.32153209109730857}
- {id: 2, label: BODY, length: 0.06394862597806837, volume: 0.0370237239396118, height: 0.6928571428571428}
- {id: 3, label: HEAD_UPARM, length: 0.1955837828700373, volume: 0.2748023005032351,
  height: 0.8711779448621555}
- {id: 4, label: ARM_A, length: 0.14731597116257922, volume: 0.08725736879942489,
  height: 0.7084249084249084}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
