id: syn-3934
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2910
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2910
nodes:
- {id: 0, label: LEG_B, length: 0.23627391503120512, volume: 0.22726136931534235,
  height: 0.32265512265512264}
- {id: 1, label: LEG_A, length: 0.23134214999759342, volume: 0.2362568715642179, height: 0.3291943828529194}
- {id: 2, label: BODY, length: 0.08252879566632793, volume: 0.19802598700649676, height: 0.7867599067599067}
- {id: 3, label: ARM_A, length: 0.15020352167337275, volume: 0.09570214892553723,
  height: 0.7463272727272728}
- {id: 4, label: ARM_B, length: 0.15062062669790754, volume: 0.0864567716141929, height: 0.7092307692307692}
- {id: 5, label: LOWBODY, length: 0.05447980396419187, volume: 0.02798600699650175,
  height: 0.7730909090909092}
- {id: 6, label: HEAD, length: 0.09455118696940129, volume: 0.12831084457771116, height: 0.934318181818182}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
