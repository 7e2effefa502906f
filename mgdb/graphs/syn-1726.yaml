id: syn-1726
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.020240172785178923, volume: 0.0011285620238878963,
  height: 0.5472972972972973}
- {id: 1, label: UNLABELED, length: 0.027219480921518407, volume: 0.0022571240477757925,
  height: 0.5337837837837838}
- {id: 2, label: ARM_B, length: 0.14475880772733274, volume: 0.08652308849807205,
  height: 0.7190990990990991}
- {id: 3, label: BODY, length: 0.01369103066066219, volume: 0.01100347973290699, height: 0.7717717717717717}
- {id: 4, label: HEAD, length: 0.08940718346424849, volume: 0.12893821122919216, height: 0.8980855855855856}
- {id: 5, label: LOWBODY, length: 0.08237030014031399, volume: 0.19119721621367447,
  height: 0.6486486486486487}
- {id: 6, label: LEG_B, length: 0.23862000252539273, volume: 0.2560895325872285, height: 0.2784958871915394}
- {id: 7, label: ARM_A, length: 0.15319528691022133, volume: 0.10918837581115397,
  height: 0.689189189189189}
- {id: 8, label: LEG_A, length: 0.2304977348651311, volume: 0.2136744098561084, height: 0.26930501930501927}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
