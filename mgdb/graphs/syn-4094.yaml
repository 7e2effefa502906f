id: syn-4094
topology: ARM+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_A, length: 0.1518428925765333, volume: 0.0962991920771436, height: 0.7884931506849314}
- {id: 1, label: BODY, length: 0.0884862913908424, volume: 0.22191816523325517, height: 0.6852001074402364}
- {id: 2, label: LEG_A, length: 0.23780867732630684, volume: 0.19442272608808966,
  height: 0.2446183953033268}
- {id: 3, label: HEAD, length: 0.07810853808177455, volume: 0.11545478238206933, height: 0.9099804305283757}
- {id: 4, label: LOWBODY, length: 0.019153140505929, volume: 0.043132655720615067,
  height: 0.5422374429223744}
- {id: 5, label: LEG_A, length: 0.1942847969967224, volume: 0.1591086786551994, height: 0.7074858170748581}
- {id: 6, label: LEG_B, length: 0.2303156631218914, volume: 0.16966379984362784, height: 0.25958904109589037}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 5]
- [4, 6]
