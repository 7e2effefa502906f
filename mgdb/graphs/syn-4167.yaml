id: syn-4167
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1050
nodes:
- {id: 0, label: LEG_A, length: 0.2299829696060691, volume: 0.2703634916423454, height: 0.35211640211640205}
- {id: 1, label: ARM_A, length: 0.17329207287517387, volume: 0.09976120986999204,
  height: 0.7171474358974358}
- {id: 2, label: BODY, length: 0.08940028633244607, volume: 0.18638896258954626, height: 0.6535493827160493}
- {id: 3, label: HEAD, length: 0.09660412306705563, volume: 0.11130273282037674, height: 0.89453125}
- {id: 4, label: LEG_B, length: 0.24173029717430142, volume: 0.23905545237463513,
  height: 0.24631734006734002}
- {id: 5, label: ARM_B, length: 0.1689902509449541, volume: 0.09312815070310426, height: 0.702724358974359}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
