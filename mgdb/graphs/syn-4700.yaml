id: syn-4700
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1005
nodes:
- {id: 0, label: ARM_A, length: 0.12800996600834152, volume: 0.09812951679183789,
  height: 0.6778711484593837}
- {id: 1, label: LEG_A, length: 0.2030429432055446, volume: 0.13908176278872042, height: 0.2179738562091503}
- {id: 2, label: HEAD_UPARM, length: 0.09753968707371619, volume: 0.15148079920646165,
  height: 0.9056516724336795}
- {id: 3, label: BODY, length: 0.026660017087921945, volume: 0.023947853195408812,
  height: 0.7780392156862745}
- {id: 4, label: LEG_B, length: 0.20564682613818272, volume: 0.1386566529686836, height: 0.20120663650075413}
- {id: 5, label: BODY_LEGS, length: 0.16248569711220154, volume: 0.35298285390392525,
  height: 0.5882352941176471}
- {id: 6, label: ARM_B, length: 0.1766148633740916, volume: 0.09572056114496245, height: 0.7389355742296919}
edges:
- [0, 3]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
