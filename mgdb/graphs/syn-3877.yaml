id: syn-3877
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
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
- {id: 0, label: BODY_LEGS, length: 0.22529744985379335, volume: 0.5128936115070624,
  height: 0.60546875}
- {id: 1, label: BODY_LEGS, length: 0.24810187182470228, volume: 0.14811455228715822,
  height: 0.16537966537966542}
- {id: 2, label: BODY, length: 0.018681656339381857, volume: 0.02850848775430867,
  height: 0.8253968253968256}
- {id: 3, label: ARM_A, length: 0.22470581916530602, volume: 0.10833225346637296,
  height: 0.7307987711213518}
- {id: 4, label: ARM_B, length: 0.18425927442804851, volume: 0.08319295062848257,
  height: 0.7539682539682541}
- {id: 5, label: HEAD, length: 0.09895392838876803, volume: 0.11895814435661528, height: 0.905952380952381}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
