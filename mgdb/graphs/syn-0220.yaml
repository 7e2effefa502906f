id: syn-0220
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.18430199689517066, volume: 0.10764099454214676,
  height: 0.8138836179633144}
- {id: 1, label: LEG_B, length: 0.2462381386305612, volume: 0.21043056397816856, height: 0.2797704447632712}
- {id: 2, label: BODY, length: 0.10053599357193238, volume: 0.2340812613705276, height: 0.6990740740740741}
- {id: 3, label: LEG_A, length: 0.2579932616760556, volume: 0.24029714978775016, height: 0.274936061381074}
- {id: 4, label: HEAD_UPARM, length: 0.21093060922628007, volume: 0.2075500303214069,
  height: 0.962690631808279}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
