id: syn-4029
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1320
nodes:
- {id: 0, label: UNLABELED, length: 0.028342094762229268, volume: 0.0016713808176909233,
  height: 0.98}
- {id: 1, label: ARM_B, length: 0.16091837389788424, volume: 0.07701208536898947,
  height: 0.8148809523809525}
- {id: 2, label: LEG_B, length: 0.21088212822384844, volume: 0.20159424016456673,
  height: 0.3415873015873016}
- {id: 3, label: LOWBODY, length: 0.0663633841868472, volume: 0.16662381074826438,
  height: 0.5745370370370371}
- {id: 4, label: LEG_A, length: 0.25369569651529583, volume: 0.2980200565698123, height: 0.26823671497584545}
- {id: 5, label: BODY, length: 0.020487235925965394, volume: 0.029056312676780667,
  height: 0.7055555555555556}
- {id: 6, label: HEAD, length: 0.07370305695721355, volume: 0.1151967086654667, height: 0.8192307692307693}
- {id: 7, label: ARM_A, length: 0.18560802953071606, volume: 0.11082540498842891,
  height: 0.6206093189964157}
edges:
- [0, 1]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
