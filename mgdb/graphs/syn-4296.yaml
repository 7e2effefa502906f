id: syn-4296
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 240
nodes:
- {id: 0, label: HEAD, length: 0.08548899605484783, volume: 0.15087298413967748, height: 0.923076923076923}
- {id: 1, label: ARM_A, length: 0.13764807822011052, volume: 0.07916833266693324,
  height: 0.7417355371900826}
- {id: 2, label: BODY, length: 0.022983188839212958, volume: 0.021058243369318937,
  height: 0.8106060606060604}
- {id: 3, label: ARM_B, length: 0.16086630446379388, volume: 0.11408769825403171,
  height: 0.7297979797979797}
- {id: 4, label: LOWBODY, length: 0.06526562076304454, volume: 0.15007330401172866,
  height: 0.712121212121212}
- {id: 5, label: LEG_A, length: 0.2799076687385528, volume: 0.2419032387045182, height: 0.3043771043771043}
- {id: 6, label: LEG_B, length: 0.24784014292043746, volume: 0.24283619885379182,
  height: 0.3181818181818182}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
