id: syn-4509
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1455
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1455
nodes:
- {id: 0, label: ARM_B, length: 0.17026568479999146, volume: 0.11403133293382414,
  height: 0.8317191283292977}
- {id: 1, label: HEAD, length: 0.09756051623179407, volume: 0.13320777330707986, height: 0.8411016949152542}
- {id: 2, label: LEG_B, length: 0.23137087880671578, volume: 0.26692920126701475,
  height: 0.2903657448706512}
- {id: 3, label: BODY, length: 0.06536154042621976, volume: 0.12464686242616213, height: 0.6117103235747304}
- {id: 4, label: ARM_A, length: 0.17023094528641788, volume: 0.09442684701652254,
  height: 0.6927966101694915}
- {id: 5, label: LEG_A, length: 0.059505260500270545, volume: 0.12986901806352194,
  height: 0.4783427495291901}
- {id: 6, label: LEG_B, length: 0.16710088296525355, volume: 0.116856433524527, height: 0.2331969608416131}
- {id: 7, label: LEG_A, length: 0.038604290983336884, volume: 0.020032531461347484,
  height: 0.47796610169491516}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
