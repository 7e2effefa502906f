id: syn-2508
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.1908016016947677, volume: 0.10157945954038475, height: 0.7802706552706551}
- {id: 1, label: BODY, length: 0.07516694259170793, volume: 0.1827232577288719, height: 0.6482371794871794}
- {id: 2, label: LEG_B, length: 0.23786249026167683, volume: 0.23916460812935098,
  height: 0.26050190943807955}
- {id: 3, label: HEAD_UPARM, length: 0.2604299928813666, volume: 0.2419342765177034,
  height: 0.891025641025641}
- {id: 4, label: LEG_A, length: 0.23573897257048096, volume: 0.23459839808368887,
  height: 0.2756410256410256}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
