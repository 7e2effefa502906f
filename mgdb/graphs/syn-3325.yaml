id: syn-3325
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16707881845159708, volume: 0.090468299269625, height: 0.7867243867243868}
- {id: 1, label: UNLABELED, length: 0.01531422768988489, volume: 0.0011661449702326154,
  height: 0.7207792207792207}
- {id: 2, label: UNLABELED, length: 0.01824253019699272, volume: 0.0015957773276867367,
  height: 0.7012987012987013}
- {id: 3, label: BODY, length: 0.020128212209527707, volume: 0.021358865770576323,
  height: 0.773809523809524}
- {id: 4, label: HEAD, length: 0.08160914667720413, volume: 0.14153317375560057, height: 0.9020562770562771}
- {id: 5, label: ARM_A, length: 0.1484859416745909, volume: 0.09777204934634506, height: 0.7640692640692639}
- {id: 6, label: LEG_B, length: 0.2166712905559132, volume: 0.21763947707604495, height: 0.2727272727272727}
- {id: 7, label: LOWBODY, length: 0.08897066324667076, volume: 0.20364573743325357,
  height: 0.6493506493506495}
- {id: 8, label: LEG_A, length: 0.24349916929761867, volume: 0.22482047505063524,
  height: 0.25145067698259194}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 7]
- [6, 7]
- [6, 8]
- [7, 8]
