id: syn-3036
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17897790284988754, volume: 0.10563969860719992,
  height: 0.8549342105263157}
- {id: 1, label: LEG_B, length: 0.21615409075870584, volume: 0.23350331075424308,
  height: 0.275354609929078}
- {id: 2, label: BODY, length: 0.0714627475313046, volume: 0.1850978004414339, height: 0.6814814814814816}
- {id: 3, label: HEAD, length: 0.1324541296344673, volume: 0.12656975416698377, height: 0.9337121212121212}
- {id: 4, label: LEG_A, length: 0.2249013120288422, volume: 0.24522414186772204, height: 0.27058333333333334}
- {id: 5, label: ARM_A, length: 0.17604981719679247, volume: 0.10396529416241722,
  height: 0.8549342105263157}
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
