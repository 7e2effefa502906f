id: syn-3063
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1754878793184637, volume: 0.09511450381679389, height: 0.8181126331811261}
- {id: 1, label: LEG_B, length: 0.2427728596722485, volume: 0.25595419847328243, height: 0.26311516996448503}
- {id: 2, label: BODY, length: 0.07910404573858025, volume: 0.1867175572519084, height: 0.6578028471662638}
- {id: 3, label: HEAD, length: 0.10601832408903966, volume: 0.12870229007633588, height: 0.9178082191780823}
- {id: 4, label: ARM_A, length: 0.17826326293355713, volume: 0.09778625954198474,
  height: 0.8184931506849314}
- {id: 5, label: LEG_A, length: 0.21835362824811072, volume: 0.23572519083969465,
  height: 0.2740718681755014}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
