id: syn-1989
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1944005518982394, volume: 0.10070257611241218, height: 0.825793650793651}
- {id: 1, label: LEG_B, length: 0.2693144733188001, volume: 0.25253708040593287, height: 0.2678289992119779}
- {id: 2, label: BODY, length: 0.07625876715018574, volume: 0.18871975019516005, height: 0.6739417989417988}
- {id: 3, label: HEAD, length: 0.08074926389331273, volume: 0.12470725995316159, height: 0.8949652777777777}
- {id: 4, label: ARM_A, length: 0.16018877846784632, volume: 0.10128805620608898,
  height: 0.8527777777777775}
- {id: 5, label: LEG_A, length: 0.21908816527161573, volume: 0.23204527712724432,
  height: 0.30567426400759723}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
