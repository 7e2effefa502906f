id: syn-3750
topology: BODY_ARM+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 30
nodes:
- {id: 0, label: LEG_B, length: 0.31054877161743627, volume: 0.24298336798336798,
  height: 0.2730475040257648}
- {id: 1, label: BODY_ARM, length: 0.12562749376407006, volume: 0.28092515592515593,
  height: 0.7150205761316873}
- {id: 2, label: LEG_A, length: 0.30905842767503516, volume: 0.24402286902286902,
  height: 0.26766817838246415}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.25476530694345856, volume: 0.23206860706860705,
  height: 0.9034586056644881}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
