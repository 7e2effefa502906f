id: syn-4290
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.15172037650591985, volume: 0.10917371502927782,
  height: 0.7252332737740718}
- {id: 1, label: BODY, length: 0.017350750626047018, volume: 0.01600520494469746,
  height: 0.7960426179604261}
- {id: 2, label: HEAD_UPARM, length: 0.08877794876278654, volume: 0.16577748861418348,
  height: 0.9106327462491847}
- {id: 3, label: LEG_B, length: 0.22906302215263005, volume: 0.1774886141834743, height: 0.253366116379815}
- {id: 4, label: LOWBODY, length: 0.11166146493633787, volume: 0.26779440468445026,
  height: 0.6438356164383562}
- {id: 5, label: ARM_A, length: 0.12699682002827997, volume: 0.08028627195836045,
  height: 0.7284306657053593}
- {id: 6, label: LEG_A, length: 0.24706327396647454, volume: 0.18243331164606377,
  height: 0.23499276088651294}
- {id: 7, label: UNLABELED, length: 0.027366343021524, volume: 0.001040988939492518,
  height: 0.6038812785388128}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
