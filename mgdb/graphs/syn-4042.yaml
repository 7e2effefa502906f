id: syn-4042
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1710
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1710
nodes:
- {id: 0, label: ARM_B, length: 0.1939528029867758, volume: 0.1033359395360959, height: 0.7834383753501402}
- {id: 1, label: LEG_B, length: 0.2291715126791617, volume: 0.25123794631222307, height: 0.20195578231292516}
- {id: 2, label: BODY, length: 0.07046044136801352, volume: 0.1614542611415168, height: 0.4931972789115645}
- {id: 3, label: HEAD, length: 0.09026251407921675, volume: 0.11910346624967422, height: 0.802170868347339}
- {id: 4, label: LOWBODY, length: 0.04854957979603397, volume: 0.06854313265572062,
  height: 0.41607142857142854}
- {id: 5, label: LEG_A, length: 0.2236846599194843, volume: 0.21800886108939274, height: 0.2066326530612245}
- {id: 6, label: ARM_A, length: 0.143918489171314, volume: 0.0783163930153766, height: 0.7992216117216119}
edges:
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 6]
- [4, 5]
