id: syn-4401
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1920
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1920
nodes:
- {id: 0, label: LEG_B, length: 0.2545227112174185, volume: 0.24739930648172848, height: 0.2658636897767332}
- {id: 1, label: ARM_B, length: 0.1657353790428008, volume: 0.10016004267804748, height: 0.7691024357691024}
- {id: 2, label: BODY, length: 0.07862152216278404, volume: 0.1716457722059216, height: 0.6621621621621622}
- {id: 3, label: LEG_A, length: 0.2457793152008213, volume: 0.22766070952253933, height: 0.2664512338425381}
- {id: 4, label: UNLABELED, length: 0.01533809830262449, volume: 0.009202453987730062,
  height: 0.7702702702702702}
- {id: 5, label: HEAD, length: 0.0934057798826602, volume: 0.1471058949053081, height: 0.891891891891892}
- {id: 6, label: ARM_A, length: 0.12191500179382056, volume: 0.0960256068284876, height: 0.6797297297297299}
- {id: 7, label: UNLABELED, length: 0.024682192397070257, volume: 0.0008002133902373967,
  height: 0.6903153153153152}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 7]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
