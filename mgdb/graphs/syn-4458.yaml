id: syn-4458
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_39:30'
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.14371294211698601, volume: 0.10072033362820675,
  height: 0.6769323671497585}
- {id: 1, label: HEAD, length: 0.0995717486543719, volume: 0.13939087577404272, height: 0.901851851851852}
- {id: 2, label: BODY_LEGS, length: 0.17735600637375704, volume: 0.39491975230633136,
  height: 0.5973936899862825}
- {id: 3, label: LEG_B, length: 0.2105496825146867, volume: 0.14153923922658915, height: 0.18448372615039277}
- {id: 4, label: ARM_A, length: 0.15153300508687473, volume: 0.10034121066599266,
  height: 0.6701388888888888}
- {id: 5, label: LEG_A, length: 0.21727661525332362, volume: 0.12308858839883735,
  height: 0.1840628507295174}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
