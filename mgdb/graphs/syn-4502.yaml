id: syn-4502
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3075
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3075
nodes:
- {id: 0, label: LEG_B, length: 0.09892347565678582, volume: 0.0446815605201734, height: 0.12931034482758622}
- {id: 1, label: LEG_A, length: 0.20875811904823216, volume: 0.17239079693231077,
  height: 0.39001189060642094}
- {id: 2, label: LEG_A, length: 0.12148829778029156, volume: 0.10303434478159386,
  height: 0.4310344827586207}
- {id: 3, label: BODY_LEGS, length: 0.11800580069286794, volume: 0.289513171057019,
  height: 0.7417173766058147}
- {id: 4, label: BODY, length: 0.034161024587759076, volume: 0.03942980993664555,
  height: 0.9080459770114943}
- {id: 5, label: ARM_A, length: 0.18538194964696, volume: 0.13387795931977325, height: 0.8009195402298852}
- {id: 6, label: ARM_B, length: 0.16781675865945087, volume: 0.08036012004001333,
  height: 0.7899106002554278}
- {id: 7, label: HEAD, length: 0.06546457392765258, volume: 0.13671223741247082, height: 0.9733542319749215}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
