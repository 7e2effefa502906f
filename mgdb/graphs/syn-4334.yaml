id: syn-4334
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 780
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2596785773544089, volume: 0.5145667801740446,
  height: 0.5332236842105263}
- {id: 1, label: ARM_B, length: 0.14452327850681376, volume: 0.10745365115399166,
  height: 0.6835839598997495}
- {id: 2, label: BODY_LEGS, length: 0.32937743179964557, volume: 0.12851557573464495,
  height: 0.12567132116004298}
- {id: 3, label: ARM_A, length: 0.16567497197798986, volume: 0.09534619750283768,
  height: 0.6990131578947368}
- {id: 4, label: HEAD_UPARM, length: 0.10074574036114184, volume: 0.154117795434481,
  height: 0.9070175438596492}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [3, 4]
