id: syn-1755
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 2
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.028837493217110186, volume: 0.0009310986964618251,
  height: 0.7546948356807512}
- {id: 1, label: UNLABELED, length: 0.03739724832126883, volume: 0.008007448789571695,
  height: 0.7502347417840377}
- {id: 2, label: ARM_A, length: 0.116505414407393, volume: 0.0904096834264432, height: 0.852448021462106}
- {id: 3, label: LEG_B, length: 0.2994129105904739, volume: 0.25204841713221604, height: 0.30292360221937686}
- {id: 4, label: BODY_ARM, length: 0.11464999129057916, volume: 0.2550279329608939,
  height: 0.7318420325876831}
- {id: 5, label: LEG_A, length: 0.30599984386813905, volume: 0.22253258845437615,
  height: 0.3051643192488264}
- {id: 6, label: HEAD_UPARM, length: 0.09719709830503574, volume: 0.17104283054003724,
  height: 0.924160346695558}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
