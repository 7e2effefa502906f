id: syn-4611
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2445
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2445
nodes:
- {id: 0, label: LEG_A, length: 0.05810322017932967, volume: 0.11462782184258694,
  height: 0.5304695304695306}
- {id: 1, label: LEG_B, length: 0.18462910285018866, volume: 0.11333129957291031,
  height: 0.21531100478468898}
- {id: 2, label: LEG_A, length: 0.06250781282986767, volume: 0.033099450884685785,
  height: 0.4185814185814186}
- {id: 3, label: LEG_B, length: 0.07900212342321972, volume: 0.149633923123856, height: 0.5177489177489177}
- {id: 4, label: LOWBODY, length: 0.07979651624159574, volume: 0.17754728492983526,
  height: 0.6888888888888888}
- {id: 5, label: BODY, length: 0.028691486027486477, volume: 0.0350823672971324, height: 0.793073593073593}
- {id: 6, label: ARM_A, length: 0.15355893449066046, volume: 0.0803843807199512, height: 0.7356601731601731}
- {id: 7, label: HEAD, length: 0.0830464585085737, volume: 0.12873703477730322, height: 0.9128787878787878}
- {id: 8, label: LEG_A, length: 0.08950019980373518, volume: 0.07901159243441123,
  height: 0.3246753246753247}
- {id: 9, label: ARM_B, length: 0.15698470975971465, volume: 0.08823978035387432,
  height: 0.708314673831915}
- {id: 10, label: UNLABELED, length: 0.024179435885628132, volume: 0.0003050640634533252,
  height: 0.5844155844155844}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 8]
- [3, 4]
- [3, 8]
- [4, 5]
- [4, 9]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 7]
- [9, 10]
