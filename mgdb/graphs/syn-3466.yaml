id: syn-3466
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2629119615352389, volume: 0.2398627955408551, height: 0.2725194330132602}
- {id: 1, label: BODY_ARM, length: 0.09706438494810415, volume: 0.20445914492220996,
  height: 0.6538368433793271}
- {id: 2, label: HEAD_UPARM, length: 0.12258355063843468, volume: 0.19741516599289477,
  height: 0.8765432098765432}
- {id: 3, label: LEG_A, length: 0.28971961995752227, volume: 0.24433419086120295,
  height: 0.2503832808843701}
- {id: 4, label: ARM_A, length: 0.2277204829207001, volume: 0.11392870268283718, height: 0.8330084470435347}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
