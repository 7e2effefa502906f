id: syn-0086
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17129372920846214, volume: 0.09966284558327713,
  height: 0.7554945054945055}
- {id: 1, label: LEG_B, length: 0.2619747892639666, volume: 0.26163182737693863, height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.07916418044525612, volume: 0.19244774106540796, height: 0.6802413273001509}
- {id: 3, label: LEG_A, length: 0.24163059943280749, volume: 0.2418071476736345, height: 0.4509971509971511}
- {id: 4, label: HEAD, length: 0.08306749990875875, volume: 0.10694538098449088, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.16286920174074887, volume: 0.09750505731625084,
  height: 0.7550366300366302}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
