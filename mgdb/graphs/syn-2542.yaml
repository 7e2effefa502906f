id: syn-2542
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.024402605990650233, volume: 0.0026452227277536772,
  height: 0.65}
- {id: 1, label: ARM_B, length: 0.16272991661088135, volume: 0.09364088456248017,
  height: 0.7582101806239738}
- {id: 2, label: LEG_B, length: 0.24061239795069328, volume: 0.26177124113850386,
  height: 0.27050264550264547}
- {id: 3, label: BODY, length: 0.07074548108062946, volume: 0.18241455930589356, height: 0.6792717086834735}
- {id: 4, label: HEAD, length: 0.07944250565192798, volume: 0.11501428420272987, height: 0.8981481481481483}
- {id: 5, label: LEG_A, length: 0.24061239795069328, volume: 0.2509787324092689, height: 0.27050264550264547}
- {id: 6, label: ARM_A, length: 0.1570520887738741, volume: 0.09088985292561634, height: 0.7586206896551723}
- {id: 7, label: UNLABELED, length: 0.02440260599065025, volume: 0.0026452227277536772,
  height: 0.65}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
