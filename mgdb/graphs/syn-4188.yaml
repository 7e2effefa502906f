id: syn-4188
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 510
nodes:
- {id: 0, label: LEG_A, length: 0.2353569446208841, volume: 0.24733727810650888, height: 0.2839773684844108}
- {id: 1, label: ARM_A, length: 0.18972470354398333, volume: 0.10374753451676527,
  height: 0.7627640845070423}
- {id: 2, label: BODY, length: 0.08947877621540075, volume: 0.20118343195266272, height: 0.6614194973764153}
- {id: 3, label: UNLABELED, length: 0.016902316646650192, volume: 0.009993425378040764,
  height: 0.7887323943661971}
- {id: 4, label: LEG_B, length: 0.2445824254560676, volume: 0.24299802761341222, height: 0.2434763620482585}
- {id: 5, label: HEAD, length: 0.07558817443507869, volume: 0.11308349769888232, height: 0.9014084507042256}
- {id: 6, label: ARM_B, length: 0.14836665908193541, volume: 0.08165680473372781,
  height: 0.715962441314554}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
