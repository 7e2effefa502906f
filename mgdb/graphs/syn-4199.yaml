id: syn-4199
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 630
nodes:
- {id: 0, label: UNLABELED, length: 0.023362623376324047, volume: 0.0012669453946534907,
  height: 0.6339662447257383}
- {id: 1, label: ARM_A, length: 0.13721651143688623, volume: 0.08019764348156595,
  height: 0.7556411667583928}
- {id: 2, label: HEAD, length: 0.06631933692668376, volume: 0.10515646775623971, height: 0.9234014930217462}
- {id: 3, label: BODY, length: 0.016224142520027483, volume: 0.018877486380337007,
  height: 0.8227848101265822}
- {id: 4, label: LOWBODY, length: 0.1025874121571022, volume: 0.2815152666920056,
  height: 0.6772151898734178}
- {id: 5, label: ARM_B, length: 0.18111340415311653, volume: 0.11301152920309135,
  height: 0.740787623066104}
- {id: 6, label: LEG_A, length: 0.2387492276538858, volume: 0.1944761180793108, height: 0.27224779439969304}
- {id: 7, label: LEG_B, length: 0.23442734177597402, volume: 0.20549854301279616,
  height: 0.32189651343548736}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
