id: syn-4016
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 930
nodes:
- {id: 0, label: LEG_B, length: 0.10157798442643504, volume: 0.1828268818560081, height: 0.5588235294117646}
- {id: 1, label: LEG_A, length: 0.10231102836749523, volume: 0.16757029378388605,
  height: 0.5482506728181468}
- {id: 2, label: BODY, length: 0.08283574261884305, volume: 0.20690959525910985, height: 0.806184012066365}
- {id: 3, label: LEG_A, length: 0.12413436835245764, volume: 0.06190896482158619,
  height: 0.20855614973262027}
- {id: 4, label: LEG_B, length: 0.05696746685141194, volume: 0.01576093809103518,
  height: 0.3908496732026143}
- {id: 5, label: LEG_A, length: 0.12216485706404831, volume: 0.06342201487832556,
  height: 0.17771553065670712}
- {id: 6, label: ARM_B, length: 0.15680120776145656, volume: 0.08788299079561217,
  height: 0.7601540616246497}
- {id: 7, label: ARM_A, length: 0.16963784943837779, volume: 0.09670911612659186,
  height: 0.7296380090497735}
- {id: 8, label: HEAD, length: 0.08356949511947434, volume: 0.11700920438784516, height: 0.923669467787115}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 6]
- [2, 7]
- [2, 8]
- [3, 4]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
