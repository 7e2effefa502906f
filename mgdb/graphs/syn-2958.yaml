id: syn-2958
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.017123368193455012, volume: 0.0011016451233842538,
  height: 0.40572390572390565}
- {id: 1, label: UNLABELED, length: 0.02210687361376336, volume: 0.001836075205640423,
  height: 0.38518518518518513}
- {id: 2, label: ARM_B, length: 0.15680265431464546, volume: 0.103334312573443, height: 0.5607112794612795}
- {id: 3, label: HEAD, length: 0.10243483719681865, volume: 0.12029964747356052, height: 0.7612794612794613}
- {id: 4, label: LOWARM_A, length: 0.07309876711904169, volume: 0.016084018801410103,
  height: 0.9238215488215488}
- {id: 5, label: BODY, length: 0.07761040030775908, volume: 0.20299647473560514, height: 0.5508791619902731}
- {id: 6, label: UNLABELED, length: 0.012478573474523951, volume: 0.008225616921269094,
  height: 0.6554433221099887}
- {id: 7, label: LEG_B, length: 0.23978472076476243, volume: 0.24463866039952994,
  height: 0.2160823925529808}
- {id: 8, label: ARM_A, length: 0.08450161356093308, volume: 0.07351645123384254,
  height: 0.7527123082678638}
- {id: 9, label: LEG_A, length: 0.21405819145429733, volume: 0.2279670975323149, height: 0.2323232323232323}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 8]
- [7, 9]
