id: syn-1954
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17732044361400207, volume: 0.10619302697114932,
  height: 0.7360919540229887}
- {id: 1, label: LEG_B, length: 0.22793717792948914, volume: 0.2514801240484917, height: 0.3}
- {id: 2, label: BODY, length: 0.08391500338222585, volume: 0.19133540080819475, height: 0.6674509803921568}
- {id: 3, label: HEAD, length: 0.07870793246374301, volume: 0.12179306456160137, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.2713848359495861, volume: 0.22450897472042103, height: 0.25730496453900703}
- {id: 5, label: ARM_A, length: 0.16073460666095374, volume: 0.10468940889014192,
  height: 0.6874074074074072}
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
