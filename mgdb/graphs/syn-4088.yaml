id: syn-4088
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_A, length: 0.18544917267236113, volume: 0.10198188738679616,
  height: 0.7323019221753397}
- {id: 1, label: LEG_B, length: 0.28191980487639007, volume: 0.18598241239007743,
  height: 0.24227259346482186}
- {id: 2, label: HEAD_UPARM, length: 0.10978820508808088, volume: 0.17298858117863233,
  height: 0.8924050632911393}
- {id: 3, label: BODY_ARM, length: 0.1407678546025022, volume: 0.34702716891980573,
  height: 0.6455696202531646}
- {id: 4, label: LEG_A, length: 0.2820749627606657, volume: 0.19201995012468825, height: 0.24492198999116854}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
