id: syn-2229
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.1805859294419353, volume: 0.11190370040124833, height: 0.7054309327036599}
- {id: 1, label: BODY_LEGS, length: 0.4338268259456276, volume: 0.6471986922276712,
  height: 0.35271078128220984}
- {id: 2, label: UNLABELED, length: 0.01748232459694004, volume: 0.006538861643632041,
  height: 0.7662337662337662}
- {id: 3, label: HEAD, length: 0.12948677741122852, volume: 0.14192301976519542, height: 0.8896103896103896}
- {id: 4, label: ARM_A, length: 0.23861814260426864, volume: 0.09243572596225295,
  height: 0.6802507836990594}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
