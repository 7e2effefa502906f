id: syn-3007
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 2
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22812177683232396, volume: 0.22521299856744326,
  height: 0.25920373146759956}
- {id: 1, label: LOWBODY, length: 0.08135069068632075, volume: 0.21322476061222953,
  height: 0.6206896551724138}
- {id: 2, label: LEG_A, length: 0.23761874231077248, volume: 0.24632436100429767,
  height: 0.25344419988587263}
- {id: 3, label: ARM_B, length: 0.16888702089672228, volume: 0.09688607404056397,
  height: 0.9059561128526648}
- {id: 4, label: BODY, length: 0.013311171816565366, volume: 0.01130965844831486,
  height: 0.7343550446998723}
- {id: 5, label: HEAD, length: 0.07483248028339112, volume: 0.12025936816708135, height: 0.8390804597701149}
- {id: 6, label: ARM_A, length: 0.1508396460915297, volume: 0.08391766568649628, height: 0.7679597701149427}
- {id: 7, label: UNLABELED, length: 0.023940878763334453, volume: 0.0016587499057528462,
  height: 0.8904214559386973}
- {id: 8, label: UNLABELED, length: 0.021097592319039925, volume: 0.0012063635678202518,
  height: 0.9118773946360154}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
