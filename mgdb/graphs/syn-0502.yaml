id: syn-0502
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 0
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23291015654730088, volume: 0.23797495000526264,
  height: 0.2743973664649038}
- {id: 1, label: ARM_B, length: 0.17377854946548862, volume: 0.11356699294811072,
  height: 0.7071327350023618}
- {id: 2, label: LOWBODY, length: 0.07476977860172213, volume: 0.1950321018840122,
  height: 0.6706240487062405}
- {id: 3, label: LEG_A, length: 0.2507360513817799, volume: 0.2254499526365646, height: 0.26372399797057317}
- {id: 4, label: BODY, length: 0.03650209080362466, volume: 0.05294179560046312, height: 0.8028919330289194}
- {id: 5, label: HEAD, length: 0.057802909312490686, volume: 0.10788338069676875,
  height: 0.9105022831050227}
- {id: 6, label: ARM_A, length: 0.17350046388759297, volume: 0.06715082622881803,
  height: 0.9628614916286149}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
