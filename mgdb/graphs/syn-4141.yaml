id: syn-4141
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.19265011544506036, volume: 0.11388047369870558,
  height: 0.7661375661375661}
- {id: 1, label: LOWBODY, length: 0.07233673954120098, volume: 0.18218121729551084,
  height: 0.6187169312169313}
- {id: 2, label: LEG_B, length: 0.2505557758378008, volume: 0.2404296337097218, height: 0.23998708010335915}
- {id: 3, label: HEAD, length: 0.08718423451477168, volume: 0.12613605067474523, height: 0.8611111111111112}
- {id: 4, label: BODY, length: 0.014265707014393083, volume: 0.021619388598182316,
  height: 0.7345679012345678}
- {id: 5, label: LEG_A, length: 0.22050599321584063, volume: 0.22817405673368216,
  height: 0.28179824561403505}
- {id: 6, label: ARM_A, length: 0.16250143443093257, volume: 0.08757917928945193,
  height: 0.8827160493827161}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
