id: syn-1518
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l+a_pose+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
  left_arm_pose: a_pose
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.038674349533763794, volume: 0.004786597526924612,
  height: 0.7432432432432432}
- {id: 1, label: ARM_B, length: 0.16844981763787403, volume: 0.09161015822364048,
  height: 0.8169136878814296}
- {id: 2, label: LEG_B, length: 0.22464840645224732, volume: 0.22576785001994418,
  height: 0.27634611355541583}
- {id: 3, label: BODY, length: 0.08875547877576459, volume: 0.22723042148650446, height: 0.6826826826826827}
- {id: 4, label: HEAD, length: 0.06914493160284964, volume: 0.11009174311926606, height: 0.9111969111969112}
- {id: 5, label: ARM_A, length: 0.1662673262038972, volume: 0.0997207818109294, height: 0.7630308880308881}
- {id: 6, label: LEG_A, length: 0.24405968979360348, volume: 0.24079244781279088,
  height: 0.2608778991757714}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
