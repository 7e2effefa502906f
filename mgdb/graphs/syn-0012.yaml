id: syn-0012
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17469063702735488, volume: 0.0943700596870463, height: 0.8371352785145886}
- {id: 1, label: LEG_B, length: 0.2434295562396957, volume: 0.24100661396999515, height: 0.24858299595141695}
- {id: 2, label: BODY, length: 0.07552723225448148, volume: 0.2050330698499758, height: 0.6164102564102563}
- {id: 3, label: HEAD, length: 0.08549099720176909, volume: 0.11921277625423454, height: 0.8760180995475112}
- {id: 4, label: LEG_A, length: 0.2398150091525607, volume: 0.24826584933053716, height: 0.2575091575091575}
- {id: 5, label: ARM_A, length: 0.18104656812413802, volume: 0.09211163090821099,
  height: 0.8376657824933684}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
