id: syn-2054
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r+hands_on_head+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
  left_arm_pose: hands_on_head
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23188654787653304, volume: 0.23050113036925396,
  height: 0.38931769064526084}
- {id: 1, label: ARM_A, length: 0.1649826969061737, volume: 0.10418236623963828, height: 0.6686256781193489}
- {id: 2, label: BODY, length: 0.07982718497290363, volume: 0.17115674453654858, height: 0.6653481012658228}
- {id: 3, label: LEG_A, length: 0.25982443081317647, volume: 0.2646948003014318, height: 0.2571357656986845}
- {id: 4, label: HEAD_UPARM, length: 0.2634791394312132, volume: 0.22946495855312732,
  height: 0.8955022892539726}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
