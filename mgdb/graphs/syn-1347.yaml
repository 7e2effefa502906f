id: syn-1347
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17996072273830102, volume: 0.09798190675017397,
  height: 0.7585532746823069}
- {id: 1, label: LOWBODY, length: 0.07497259303788302, volume: 0.17661795407098121,
  height: 0.6515151515151517}
- {id: 2, label: BODY, length: 0.030202120304075913, volume: 0.04370215727209464,
  height: 0.7954545454545456}
- {id: 3, label: HEAD, length: 0.07107440336424456, volume: 0.10452331245650662, height: 0.9166666666666667}
- {id: 4, label: LEG_B, length: 0.23728671781503868, volume: 0.25177453027139873,
  height: 0.2715909090909091}
- {id: 5, label: ARM_A, length: 0.16032232973725807, volume: 0.07042449547668754,
  height: 0.9434343434343437}
- {id: 6, label: LEG_A, length: 0.2461811130031988, volume: 0.25497564370215725, height: 0.3023415977961433}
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
