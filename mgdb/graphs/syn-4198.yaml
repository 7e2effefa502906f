id: syn-4198
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 810
nodes:
- {id: 0, label: ARM_A, length: 0.1561329795830012, volume: 0.0949682989343046, height: 0.708904109589041}
- {id: 1, label: HEAD, length: 0.08650573316706815, volume: 0.12464589235127478, height: 0.8968321917808217}
- {id: 2, label: BODY, length: 0.10152738830072593, volume: 0.21502765412113856, height: 0.6647640791476409}
- {id: 3, label: LEG_A, length: 0.22560823689346596, volume: 0.22001888574126535,
  height: 0.2995674116798846}
- {id: 4, label: ARM_B, length: 0.17401137137710104, volume: 0.09550789154188587,
  height: 0.7257534246575343}
- {id: 5, label: LEG_B, length: 0.25621429067863766, volume: 0.24983137731013086,
  height: 0.26744944553163735}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
