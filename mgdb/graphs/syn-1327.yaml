id: syn-1327
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16299886968889798, volume: 0.10037523452157597,
  height: 0.8474038842647642}
- {id: 1, label: LEG_B, length: 0.2553586051337619, volume: 0.2425623157330474, height: 0.2479101358411704}
- {id: 2, label: BODY, length: 0.015222054623629846, volume: 0.021709997319753416,
  height: 0.6883780332056194}
- {id: 3, label: HEAD, length: 0.07385561473564449, volume: 0.10586974001608147, height: 0.7816091954022988}
- {id: 4, label: LOWBODY, length: 0.08565015597494265, volume: 0.19726614848566068,
  height: 0.5809386973180076}
- {id: 5, label: LEG_A, length: 0.24740993193402452, volume: 0.24055213079603324,
  height: 0.25737131434282856}
- {id: 6, label: ARM_A, length: 0.1595047679090988, volume: 0.09166443312784776, height: 0.6483937518420277}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
