id: syn-3753
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.12810530387881752, volume: 0.10086934287905905,
  height: 0.748397435897436}
- {id: 1, label: HEAD, length: 0.08513044737202453, volume: 0.12158015852723086, height: 0.91529304029304}
- {id: 2, label: LEG_B, length: 0.2258551417667663, volume: 0.13500383533623111, height: 0.19577269577269574}
- {id: 3, label: BODY_LEGS, length: 0.1864909970240183, volume: 0.4133214011761697,
  height: 0.6096153846153846}
- {id: 4, label: LEG_A, length: 0.21915358329174206, volume: 0.12746100741498337,
  height: 0.19542619542619538}
- {id: 5, label: ARM_A, length: 0.15526452666663124, volume: 0.10176425466632573,
  height: 0.7771794871794869}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
