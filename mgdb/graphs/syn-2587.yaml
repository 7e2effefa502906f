id: syn-2587
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17048085143451452, volume: 0.10774883821463309,
  height: 0.719758064516129}
- {id: 1, label: BODY, length: 0.08866916810619223, volume: 0.19788176807521884, height: 0.6995098039215686}
- {id: 2, label: UNLABELED, length: 0.011782826116658322, volume: 0.007132821787528368,
  height: 0.8125}
- {id: 3, label: HEAD, length: 0.07702122262905742, volume: 0.11055873770668972, height: 0.9125000000000001}
- {id: 4, label: LEG_B, length: 0.26044287661968235, volume: 0.24759537447314384,
  height: 0.2721955128205128}
- {id: 5, label: ARM_A, length: 0.1744388830089141, volume: 0.082675888900897, height: 0.8712121212121211}
- {id: 6, label: LEG_A, length: 0.217164172084981, volume: 0.24640657084188908, height: 0.47481060606060593}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
