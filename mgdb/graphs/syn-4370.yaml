id: syn-4370
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_A, length: 0.1702128226208279, volume: 0.09992274014936903, height: 0.8119349005424955}
- {id: 1, label: HEAD, length: 0.08375503716916538, volume: 0.11292814833891321, height: 0.9042721518987341}
- {id: 2, label: LEG_A, length: 0.21687521411824004, volume: 0.16662374452742723,
  height: 0.22352320675105486}
- {id: 3, label: BODY_LEGS, length: 0.1357189316662364, volume: 0.3602884367756889,
  height: 0.6330801687763713}
- {id: 4, label: ARM_B, length: 0.18529198594176713, volume: 0.10455833118722636,
  height: 0.8887610280015343}
- {id: 5, label: LEG_B, length: 0.20814600848376316, volume: 0.1556785990213752, height: 0.22828086119225355}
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
