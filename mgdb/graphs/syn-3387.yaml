id: syn-3387
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17922602174017954, volume: 0.09713837237382275,
  height: 0.833451452870305}
- {id: 1, label: BODY_LEGS, length: 0.20407239080919315, volume: 0.5047090074861145,
  height: 0.5178763835831128}
- {id: 2, label: LEG_B, length: 0.12910196122243825, volume: 0.06749577396764067,
  height: 0.1291834002677376}
- {id: 3, label: BODY, length: 0.01921853172450679, volume: 0.011953634387829027,
  height: 0.7771084337349398}
- {id: 4, label: HEAD, length: 0.0901897887415691, volume: 0.12201159140304274, height: 0.8975903614457832}
- {id: 5, label: LEG_A, length: 0.15224169414471173, volume: 0.07105771552765032,
  height: 0.11924621563175777}
- {id: 6, label: ARM_A, length: 0.22594961161740146, volume: 0.12563390485390002,
  height: 0.8292682926829268}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
