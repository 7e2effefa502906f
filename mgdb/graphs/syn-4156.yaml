id: syn-4156
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.17316620245910957, volume: 0.09953734302709849,
  height: 0.685823754789272}
- {id: 1, label: LEG_B, length: 0.18883446847380445, volume: 0.16880370125578323,
  height: 0.19649698960043785}
- {id: 2, label: HEAD, length: 0.07392442429135242, volume: 0.11751487111698614, height: 0.7578544061302682}
- {id: 3, label: BODY, length: 0.12488687439348713, volume: 0.32941176470588235, height: 0.5289022155588873}
- {id: 4, label: LEG_A, length: 0.22923404413403453, volume: 0.18982154659616657,
  height: 0.18848705728436596}
- {id: 5, label: ARM_A, length: 0.20995398624821185, volume: 0.09491077329808328,
  height: 0.8122605363984674}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
