id: syn-2980
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02377930484560093, volume: 0.0011302840780649534,
  height: 0.7544303797468354}
- {id: 1, label: UNLABELED, length: 0.016869725599387254, volume: 0.00037676135935498455,
  height: 0.740506329113924}
- {id: 2, label: UNLABELED, length: 0.010688553618611955, volume: 0.0009795795343229597,
  height: 0.7594936708860759}
- {id: 3, label: ARM_B, length: 0.1680608586579307, volume: 0.10383543063823374, height: 0.8117599020008167}
- {id: 4, label: LEG_B, length: 0.22837553840845543, volume: 0.24662798583377288,
  height: 0.38959212376933894}
- {id: 5, label: BODY, length: 0.08277047784697471, volume: 0.17670107753748773, height: 0.6716306775874907}
- {id: 6, label: HEAD, length: 0.08282567751262096, volume: 0.12357772586843492, height: 0.8979895755770662}
- {id: 7, label: LEG_A, length: 0.22921518829299256, volume: 0.23630472458744628,
  height: 0.26202531645569616}
- {id: 8, label: ARM_A, length: 0.15741467521742564, volume: 0.11046643056288147,
  height: 0.7607594936708859}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
