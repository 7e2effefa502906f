id: syn-4161
topology: ARM+ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 660
nodes:
- {id: 0, label: ARM_C, length: 0.20186811364092333, volume: 0.09241886409736307,
  height: 0.7753719251730743}
- {id: 1, label: UNLABELED, length: 0.02853853146184389, volume: 0.002535496957403651,
  height: 0.7465753424657535}
- {id: 2, label: ARM_A, length: 0.11565606194482039, volume: 0.10712474645030425,
  height: 0.7805936073059362}
- {id: 3, label: BODY, length: 0.03303756659327959, volume: 0.05032961460446247, height: 0.8181126331811264}
- {id: 4, label: HEAD, length: 0.06909278974891438, volume: 0.10027890466531439, height: 0.9310917393109174}
- {id: 5, label: LOWBODY, length: 0.10973629574415734, volume: 0.265973630831643,
  height: 0.6511415525114155}
- {id: 6, label: LEG_A, length: 0.22030881632392166, volume: 0.19447261663286, height: 0.2602739726027397}
- {id: 7, label: LEG_B, length: 0.22176182454213952, volume: 0.18686612576064907,
  height: 0.2602739726027397}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
