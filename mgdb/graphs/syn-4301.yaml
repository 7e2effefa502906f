id: syn-4301
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_A, length: 0.15059837637862272, volume: 0.09375407484678577,
  height: 0.712300469483568}
- {id: 1, label: BODY_LEGS, length: 0.5356297390848429, volume: 0.46342417525101065,
  height: 0.2768388106416275}
- {id: 2, label: BODY, length: 0.028276781848858724, volume: 0.052679619246316346,
  height: 0.7946009389671361}
- {id: 3, label: HEAD, length: 0.07871347607494898, volume: 0.12791759029860478, height: 0.9147706753340556}
- {id: 4, label: LOWBODY, length: 0.08957628460847361, volume: 0.16195071065327946,
  height: 0.6693494299128103}
- {id: 5, label: ARM_B, length: 0.1172053420042531, volume: 0.10027382970400314, height: 0.7051643192488263}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
