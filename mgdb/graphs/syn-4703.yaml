id: syn-4703
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1545
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1545
nodes:
- {id: 0, label: LEG_B, length: 0.2198897275761289, volume: 0.14902979153141455, height: 0.20551864156515318}
- {id: 1, label: ARM_B, length: 0.174702859053225, volume: 0.10647046093919066, height: 0.7385874246339362}
- {id: 2, label: BODY_LEGS, length: 0.14265154489671614, volume: 0.34891437639760514,
  height: 0.6164127238706227}
- {id: 3, label: HEAD, length: 0.0910226938279842, volume: 0.11866118444781072, height: 0.9005167958656332}
- {id: 4, label: LEG_A, length: 0.22042283267163976, volume: 0.16201399408497438,
  height: 0.2063492063492063}
- {id: 5, label: ARM_A, length: 0.15131034197430596, volume: 0.11491019259900455,
  height: 0.742397137745975}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
