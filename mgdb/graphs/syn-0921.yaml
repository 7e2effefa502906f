id: syn-0921
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 0
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14563970219815076, volume: 0.09730363423212193,
  height: 0.8780246913580245}
- {id: 1, label: HEAD, length: 0.04418282998623184, volume: 0.051247697203148555,
  height: 0.9366666666666666}
- {id: 2, label: LOWBODY, length: 0.026061973598077576, volume: 0.03131803717970189,
  height: 0.7857777777777778}
- {id: 3, label: BODY, length: 0.030247000814357362, volume: 0.027968514486685647,
  height: 0.8533333333333334}
- {id: 4, label: BODY_LEGS, length: 0.09774237378741518, volume: 0.278764026126277,
  height: 0.6271345029239765}
- {id: 5, label: LEG_B, length: 0.21626236569121085, volume: 0.19611455367610117,
  height: 0.23841269841269838}
- {id: 6, label: HEAD, length: 0.0410843801911445, volume: 0.014151733377993636, height: 0.94}
- {id: 7, label: ARM_A, length: 0.17901063959294125, volume: 0.13054764696030816,
  height: 0.9040277777777778}
- {id: 8, label: LEG_A, length: 0.21976873414047068, volume: 0.17258415675766203,
  height: 0.23619047619047615}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 4]
- [2, 7]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 8]
- [6, 7]
