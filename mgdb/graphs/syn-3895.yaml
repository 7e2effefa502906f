id: syn-3895
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1710
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1710
nodes:
- {id: 0, label: LEG_B, length: 0.25030427541629163, volume: 0.2450229709035222, height: 0.2431610942249241}
- {id: 1, label: LOWBODY, length: 0.07582515966637522, volume: 0.18376722817764166,
  height: 0.5957671957671958}
- {id: 2, label: LEG_A, length: 0.23206744212172634, volume: 0.2503132395934846, height: 0.25595238095238093}
- {id: 3, label: ARM_B, length: 0.15457073185994635, volume: 0.09049143811777809,
  height: 0.7945326278659611}
- {id: 4, label: HEAD, length: 0.0878736591356575, volume: 0.12543505499095087, height: 0.8154761904761904}
- {id: 5, label: BODY, length: 0.013777990948261841, volume: 0.014757065293053042,
  height: 0.7010582010582012}
- {id: 6, label: ARM_A, length: 0.18558074085174125, volume: 0.09021300292356954,
  height: 0.8362775217613927}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
