id: syn-4697
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 465
nodes:
- {id: 0, label: UNLABELED, length: 0.045310460601090924, volume: 0.0019178284281183156,
  height: 0.9806576402321083}
- {id: 1, label: ARM_A, length: 0.0939868132167521, volume: 0.027439699048462052,
  height: 0.8595744680851064}
- {id: 2, label: LEG_B, length: 0.19581456569377434, volume: 0.18381647857195546,
  height: 0.19305624278410027}
- {id: 3, label: LEG_A, length: 0.1870896198549376, volume: 0.18558678173637239, height: 0.19765281999324552}
- {id: 4, label: LOWBODY, length: 0.10439425669326943, volume: 0.2929851737109981,
  height: 0.5481973995271868}
- {id: 5, label: BODY, length: 0.045333457008608656, volume: 0.029652578003983188,
  height: 0.7286052009456264}
- {id: 6, label: HEAD, length: 0.10777312179456235, volume: 0.11691377148336655, height: 0.7918439716312058}
- {id: 7, label: ARM_B, length: 0.07257459499358755, volume: 0.08549089031496644,
  height: 0.7229483282674771}
- {id: 8, label: ARM_A, length: 0.14772311014341707, volume: 0.07619679870177769,
  height: 0.8325018341892884}
edges:
- [0, 1]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
