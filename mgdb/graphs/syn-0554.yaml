id: syn-0554
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16775424083955523, volume: 0.09764837625979843,
  height: 0.8477678571428571}
- {id: 1, label: HEAD, length: 0.123963278480429, volume: 0.1282194848824188, height: 0.9417142857142858}
- {id: 2, label: LEG_B, length: 0.22691212415137618, volume: 0.22284434490481522,
  height: 0.28571428571428575}
- {id: 3, label: BODY, length: 0.08472911034696341, volume: 0.21422172452407615, height: 0.6865546218487395}
- {id: 4, label: LEG_A, length: 0.23375702912137697, volume: 0.238521836506159, height: 0.27460317460317446}
- {id: 5, label: ARM_A, length: 0.1628842170602992, volume: 0.09854423292273236, height: 0.8459821428571427}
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
