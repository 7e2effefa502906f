id: syn-3963
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3780
nodes:
- {id: 0, label: LEG_B, length: 0.2387560423694114, volume: 0.25196317357162196, height: 0.26330376940133043}
- {id: 1, label: LOWBODY, length: 0.07575911457563149, volume: 0.17749796913078797,
  height: 0.6097560975609756}
- {id: 2, label: LEG_A, length: 0.24949662530872166, volume: 0.24939073923639316,
  height: 0.2456445993031359}
- {id: 3, label: ARM_B, length: 0.15930844016985862, volume: 0.07297590035201733,
  height: 0.8397212543554006}
- {id: 4, label: BODY, length: 0.022650355227404002, volume: 0.030327646899539665,
  height: 0.7121951219512195}
- {id: 5, label: HEAD, length: 0.07933825908988747, volume: 0.12266450040617383, height: 0.8170731707317073}
- {id: 6, label: ARM_A, length: 0.17469116325908532, volume: 0.095180070403466, height: 0.8349593495934958}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
