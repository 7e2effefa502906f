id: syn-0565
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15937941638383682, volume: 0.09061416265801545,
  height: 0.810648148148148}
- {id: 1, label: BODY, length: 0.01290780274311789, volume: 0.013648059067009733,
  height: 0.7916666666666666}
- {id: 2, label: HEAD, length: 0.07668266886258665, volume: 0.11242868329790806, height: 0.9027777777777778}
- {id: 3, label: LEG_B, length: 0.24373547219236705, volume: 0.22250811052690458,
  height: 0.2777777777777778}
- {id: 4, label: LOWBODY, length: 0.08391955976584313, volume: 0.21971137711153377,
  height: 0.6666666666666666}
- {id: 5, label: ARM_A, length: 0.17228721912695472, volume: 0.10291978968564718,
  height: 0.8090277777777778}
- {id: 6, label: LEG_A, length: 0.2510878609252938, volume: 0.2381698176529813, height: 0.26697530864197516}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
