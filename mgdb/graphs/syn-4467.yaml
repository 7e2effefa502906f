id: syn-4467
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.13452077215461322, volume: 0.09804410115858975,
  height: 0.6967418546365916}
- {id: 1, label: BODY, length: 0.02435211322151458, volume: 0.02068020431045222, height: 0.7960526315789473}
- {id: 2, label: HEAD, length: 0.09414921080752521, volume: 0.1361654416344836, height: 0.9078947368421052}
- {id: 3, label: BODY_LEGS, length: 0.21396823821530225, volume: 0.46966488102653536,
  height: 0.5592105263157895}
- {id: 4, label: ARM_A, length: 0.15549665477931604, volume: 0.09218886258876291,
  height: 0.6979665071770336}
- {id: 5, label: LEG_B, length: 0.1953354300775045, volume: 0.09405755574934595, height: 0.15438596491228068}
- {id: 6, label: LEG_A, length: 0.18217758074422422, volume: 0.08919895353183006,
  height: 0.1601633393829401}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
