id: syn-3799
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1470
nodes:
- {id: 0, label: ARM_A, length: 0.13853647226751586, volume: 0.1104348928616711, height: 0.7112010796221321}
- {id: 1, label: LEG_A, length: 0.22551701338819827, volume: 0.11246354760999112,
  height: 0.16415284062342886}
- {id: 2, label: BODY_LEGS, length: 0.20498638837689004, volume: 0.41967795105870415,
  height: 0.5770609318996415}
- {id: 3, label: HEAD_UPARM, length: 0.10719146028192976, volume: 0.15582604285533155,
  height: 0.8966817496229261}
- {id: 4, label: LEG_B, length: 0.20226865251765294, volume: 0.11550652973247115,
  height: 0.17561431623931625}
- {id: 5, label: ARM_B, length: 0.12150001316781311, volume: 0.08609103588183085,
  height: 0.6923076923076923}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
