id: syn-1561
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17071801907322354, volume: 0.09907864868473763,
  height: 0.7313883299798792}
- {id: 1, label: LEG_B, length: 0.24954922926004894, volume: 0.23501134997997067,
  height: 0.24748490945674043}
- {id: 2, label: BODY, length: 0.08653969550093378, volume: 0.23260782480972095, height: 0.6275430359937402}
- {id: 3, label: HEAD, length: 0.08707661955102734, volume: 0.11069568700761118, height: 0.8864954432477217}
- {id: 4, label: LEG_A, length: 0.24365110192237083, volume: 0.23100547469622115,
  height: 0.28553137003841234}
- {id: 5, label: ARM_A, length: 0.16246533469239555, volume: 0.09160101482173856,
  height: 0.6725352112676057}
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
