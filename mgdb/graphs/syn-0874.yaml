id: syn-0874
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2371725875859423, volume: 0.24469690245850714, height: 0.28356216628527836}
- {id: 1, label: LOWBODY, length: 0.0714699774035347, volume: 0.17493565279133758,
  height: 0.6770050125313283}
- {id: 2, label: ARM_B, length: 0.18627198980073376, volume: 0.11458240880447325,
  height: 0.8762335526315789}
- {id: 3, label: LEG_A, length: 0.22886219703671387, volume: 0.23937161622437209,
  height: 0.30994152046783624}
- {id: 4, label: BODY, length: 0.013546669445410926, volume: 0.01020679861542558,
  height: 0.7763157894736842}
- {id: 5, label: HEAD, length: 0.08515605316887728, volume: 0.12984822934232718, height: 0.888157894736842}
- {id: 6, label: ARM_A, length: 0.1319648687140076, volume: 0.08200940800568031, height: 0.7330282227307398}
- {id: 7, label: UNLABELED, length: 0.01851351034880913, volume: 0.0013313215585337712,
  height: 0.5734649122807017}
- {id: 8, label: UNLABELED, length: 0.027042146495970424, volume: 0.003017662199343215,
  height: 0.5666666666666667}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
