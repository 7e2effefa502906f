id: syn-3786
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1080
nodes:
- {id: 0, label: LEG_A, length: 0.17718247715524552, volume: 0.11202800700175045,
  height: 0.2116809116809117}
- {id: 1, label: BODY_LEGS, length: 0.17925719897946168, volume: 0.3553388347086772,
  height: 0.583714896214896}
- {id: 2, label: ARM_B, length: 0.12107016819874396, volume: 0.11427856964241062,
  height: 0.6670437405731524}
- {id: 3, label: HEAD_UPARM, length: 0.11138728520536599, volume: 0.17704426106526633,
  height: 0.8963046757164405}
- {id: 4, label: LEG_A, length: 0.18399487429818087, volume: 0.11652913228307078,
  height: 0.2180960801650457}
- {id: 5, label: LEG_B, length: 0.02906996824609347, volume: 0.015003750937734437,
  height: 0.008547008547008548}
- {id: 6, label: ARM_A, length: 0.13940044632126966, volume: 0.08689672418104527,
  height: 0.6773504273504273}
- {id: 7, label: UNLABELED, length: 0.02433117276230021, volume: 0.005751437859464867,
  height: 0.02564102564102565}
- {id: 8, label: LEG_B, length: 0.03430640883333861, volume: 0.01712928232058015,
  height: 0.019230769230769235}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 7]
- [7, 8]
