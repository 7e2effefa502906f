id: syn-4371
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_A, length: 0.18269513047973698, volume: 0.09928716904276985,
  height: 0.823657791357486}
- {id: 1, label: LEG_A, length: 0.20297805845275294, volume: 0.14587576374745415,
  height: 0.199644681323562}
- {id: 2, label: BODY_LEGS, length: 0.15101429219984508, volume: 0.4103869653767821,
  height: 0.6203986614287793}
- {id: 3, label: HEAD, length: 0.08260010609759617, volume: 0.10336048879837066, height: 0.9105485232067511}
- {id: 4, label: LEG_B, length: 0.20860812718745905, volume: 0.13976578411405294,
  height: 0.19897845880524087}
- {id: 5, label: ARM_B, length: 0.17210428558260984, volume: 0.10132382892057026,
  height: 0.8786556089044085}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
