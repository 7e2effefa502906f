id: syn-4541
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_A, length: 0.17880262062861585, volume: 0.08760484622553588,
  height: 0.8822344322344322}
- {id: 1, label: HEAD, length: 0.05828311736496589, volume: 0.10844700499872914, height: 0.8524216524216524}
- {id: 2, label: BODY, length: 0.017762980742860927, volume: 0.02889095992544268,
  height: 0.7726495726495727}
- {id: 3, label: LOWBODY, length: 0.08859583185486032, volume: 0.1764805557909006,
  height: 0.6635897435897435}
- {id: 4, label: ARM_B, length: 0.2189162540985041, volume: 0.11395407947132084, height: 0.7108481262327413}
- {id: 5, label: LEG_A, length: 0.2193749213536575, volume: 0.24561552147759044, height: 0.5769230769230769}
- {id: 6, label: LEG_B, length: 0.21826427395653536, volume: 0.23900703211048038,
  height: 0.2846153846153845}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
