id: syn-4009
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 720
nodes:
- {id: 0, label: LEG_B, length: 0.2051968326193422, volume: 0.20676548840744965, height: 0.3140664160401003}
- {id: 1, label: LEG_A, length: 0.2295443555351965, volume: 0.21892816419612318, height: 0.30509768009768007}
- {id: 2, label: LOWBODY, length: 0.09464684142628715, volume: 0.2347649816292918,
  height: 0.7567460317460318}
- {id: 3, label: ARM_A, length: 0.17848338536101374, volume: 0.10110224249334854,
  height: 0.6900793650793651}
- {id: 4, label: ARM_B, length: 0.15662570665498718, volume: 0.10046876979602179,
  height: 0.6973443223443223}
- {id: 5, label: HEAD, length: 0.08152894770254802, volume: 0.11769922716330927, height: 0.9200680272108845}
- {id: 6, label: BODY, length: 0.05397393070062519, volume: 0.02027112631445585, height: 0.7843915343915345}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
