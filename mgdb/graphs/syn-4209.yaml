id: syn-4209
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_A, length: 0.16813052451901836, volume: 0.10578489951113525,
  height: 0.7457561728395061}
- {id: 1, label: LEG_A, length: 0.2647921799006071, volume: 0.2653449212384573, height: 0.3929811507936507}
- {id: 2, label: LOWBODY, length: 0.07271141626633149, volume: 0.18101575230852793,
  height: 0.7187499999999999}
- {id: 3, label: BODY, length: 0.022805880967536198, volume: 0.027838131450298745,
  height: 0.829861111111111}
- {id: 4, label: HEAD, length: 0.07702487158740907, volume: 0.11556219445953285, height: 0.9396701388888888}
- {id: 5, label: LEG_B, length: 0.2436038819610414, volume: 0.22406300923411185, height: 0.3055555555555555}
- {id: 6, label: ARM_B, length: 0.15093124479805647, volume: 0.08039109179793588,
  height: 0.8147035256410257}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
