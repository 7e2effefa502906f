id: syn-4431
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2820
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2820
nodes:
- {id: 0, label: LEG_A, length: 0.2535900318464691, volume: 0.2558108646566609, height: 0.2721205186880242}
- {id: 1, label: BODY, length: 0.083718399429699, volume: 0.20839420905830786, height: 0.6779057017543859}
- {id: 2, label: LEG_B, length: 0.23961314395702962, volume: 0.2400053127905432, height: 0.26521089958939886}
- {id: 3, label: ARM_A, length: 0.17461703067461656, volume: 0.09217691592508964,
  height: 0.8452813067150637}
- {id: 4, label: HEAD, length: 0.0761708713674076, volume: 0.11289679904369769, height: 0.9004934210526315}
- {id: 5, label: ARM_B, length: 0.17229052272477813, volume: 0.09071589852570063,
  height: 0.7663339382940111}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
