id: syn-2143
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.026777556720616387, volume: 0.0021079575397124142,
  height: 0.7414414414414414}
- {id: 1, label: UNLABELED, length: 0.02468278671843627, volume: 0.0018068207483249265,
  height: 0.7414414414414414}
- {id: 2, label: ARM_B, length: 0.15279024814041256, volume: 0.10088082511480839,
  height: 0.8064731398064731}
- {id: 3, label: BODY, length: 0.07575654865954852, volume: 0.17240081306933674, height: 0.6495495495495496}
- {id: 4, label: HEAD, length: 0.08489468423889741, volume: 0.12994052548370097, height: 0.8843843843843843}
- {id: 5, label: LEG_B, length: 0.20850912936657648, volume: 0.2406082963186027, height: 0.38760711931443637}
- {id: 6, label: ARM_A, length: 0.15332855675489673, volume: 0.11864789580667018,
  height: 0.7553088803088802}
- {id: 7, label: LEG_A, length: 0.22500478455775494, volume: 0.22969208763080626,
  height: 0.2538190364277319}
- {id: 8, label: UNLABELED, length: 0.018661906544434947, volume: 0.001204547165549951,
  height: 0.6243243243243243}
- {id: 9, label: UNLABELED, length: 0.029593798298425737, volume: 0.00271023112248739,
  height: 0.5945945945945946}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [5, 7]
- [6, 8]
- [6, 9]
- [8, 9]
