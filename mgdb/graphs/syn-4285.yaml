id: syn-4285
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.1912839770123605, volume: 0.12228586652457707, height: 0.6288976723759332}
- {id: 1, label: LEG_B, length: 0.24146608488794213, volume: 0.2460370321033702, height: 0.29165262330075276}
- {id: 2, label: HEAD, length: 0.1012023403672016, volume: 0.14106833621952844, height: 0.8903985507246378}
- {id: 3, label: BODY, length: 0.07138564356568036, volume: 0.1573198348208339, height: 0.674315619967794}
- {id: 4, label: ARM_A, length: 0.13162770472868635, volume: 0.0855201811642467, height: 0.7094547964113181}
- {id: 5, label: LEG_A, length: 0.26303424943812903, volume: 0.2477687491674437, height: 0.2705314009661835}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
