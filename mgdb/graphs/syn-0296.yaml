id: syn-0296
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1478338230750832, volume: 0.09636871508379889, height: 0.7123287671232877}
- {id: 1, label: LEG_B, length: 0.23061928519792133, volume: 0.23820608317815023,
  height: 0.40169602087410305}
- {id: 2, label: BODY, length: 0.08477349408666864, volume: 0.1893234016139044, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.08430367273010056, volume: 0.11235257603972688, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.2767087193059259, volume: 0.26210428305400374, height: 0.26900933095096274}
- {id: 5, label: ARM_A, length: 0.17576100560430033, volume: 0.1016449410304159, height: 0.7646771037181997}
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
