id: syn-4107
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 750
nodes:
- {id: 0, label: LEG_B, length: 0.124142723817648, volume: 0.06969142259414225, height: 0.19444444444444448}
- {id: 1, label: LEG_A, length: 0.09917453810390724, volume: 0.16514121338912136,
  height: 0.44471677559912853}
- {id: 2, label: LEG_A, length: 0.05090508629959733, volume: 0.013075313807531382,
  height: 0.3359053497942387}
- {id: 3, label: ARM_B, length: 0.15190591115833585, volume: 0.09322698744769874,
  height: 0.7261111111111112}
- {id: 4, label: UNLABELED, length: 0.014097511030542634, volume: 0.009806485355648535,
  height: 0.8055555555555556}
- {id: 5, label: HEAD, length: 0.07736947665595524, volume: 0.10852510460251046, height: 0.9097222222222223}
- {id: 6, label: BODY, length: 0.0785384056175427, volume: 0.19469142259414227, height: 0.6800108932461875}
- {id: 7, label: ARM_A, length: 0.15668982629345096, volume: 0.10394874476987448,
  height: 0.7382478632478631}
- {id: 8, label: LEG_B, length: 0.15285130601997257, volume: 0.07792887029288703,
  height: 0.1444763729246488}
- {id: 9, label: LEG_A, length: 0.09432521500304744, volume: 0.16396443514644352,
  height: 0.457516339869281}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 9]
- [2, 8]
- [2, 9]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
- [6, 9]
- [8, 9]
