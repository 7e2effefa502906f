id: syn-3874
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1080
nodes:
- {id: 0, label: BODY_LEGS, length: 0.09683409099930762, volume: 0.29347115007196123,
  height: 0.7625786163522014}
- {id: 1, label: LEG_A, length: 0.23135298852970312, volume: 0.19965981944262723,
  height: 0.2894694404128366}
- {id: 2, label: LEG_B, length: 0.22365984326375338, volume: 0.19835143268350122,
  height: 0.2995696789142668}
- {id: 3, label: ARM_A, length: 0.1818351089326502, volume: 0.10545597278555542, height: 0.7510107816711591}
- {id: 4, label: ARM_B, length: 0.17129744625094967, volume: 0.08465262331545205,
  height: 0.7611320754716981}
- {id: 5, label: HEAD, length: 0.09502052202363599, volume: 0.11840900170090278, height: 0.9075471698113209}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
