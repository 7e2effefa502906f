id: syn-3990
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4470
nodes:
- {id: 0, label: LEG_B, length: 0.23208594035283214, volume: 0.14991699655216448,
  height: 0.23345679012345677}
- {id: 1, label: BODY_LEGS, length: 0.11526978695005885, volume: 0.24556250798110074,
  height: 0.5928395061728394}
- {id: 2, label: ARM_B, length: 0.1074292426430585, volume: 0.08198186693908824, height: 0.6884210526315789}
- {id: 3, label: BODY, length: 0.050008103825158225, volume: 0.07406461499169965,
  height: 0.7533333333333333}
- {id: 4, label: LEG_A, length: 0.24860332928448484, volume: 0.14978929894010984,
  height: 0.20498644986449865}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.11095486107539287, volume: 0.1995913676414251,
  height: 0.9019607843137254}
- {id: 6, label: ARM_A, length: 0.13564873586901458, volume: 0.09909334695441195,
  height: 0.7026086956521739}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 5]
- [3, 6]
- [5, 6]
