id: syn-1066
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.019894410077205996, volume: 0.0034846240961756256,
  height: 0.5270270270270271}
- {id: 1, label: ARM_B, length: 0.14713390877397398, volume: 0.10436449168045998,
  height: 0.7010135135135135}
- {id: 2, label: UNLABELED, length: 0.020553608666987293, volume: 0.0006098092168307344,
  height: 0.5337837837837838}
- {id: 3, label: LEG_B, length: 0.2219821781238276, volume: 0.2323373116125098, height: 0.4104104104104105}
- {id: 4, label: BODY, length: 0.0768446549985432, volume: 0.17614774806167785, height: 0.6759759759759758}
- {id: 5, label: HEAD, length: 0.09195989328308454, volume: 0.12518512065510934, height: 0.897804054054054}
- {id: 6, label: ARM_A, length: 0.17857141694684525, volume: 0.10793623137904, height: 0.8394276629570746}
- {id: 7, label: LEG_A, length: 0.24305992912953234, volume: 0.24993466329819672,
  height: 0.27187187187187173}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
