id: syn-1953
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1810711607710442, volume: 0.1088262910798122, height: 0.8419595110771583}
- {id: 1, label: HEAD, length: 0.0846153655966514, volume: 0.12441314553990611, height: 0.8955309396485867}
- {id: 2, label: LEG_B, length: 0.2523124725307625, volume: 0.2555868544600939, height: 0.26785714285714285}
- {id: 3, label: BODY, length: 0.08437640191126884, volume: 0.17727699530516433, height: 0.6698457792207793}
- {id: 4, label: LEG_A, length: 0.2483473615267944, volume: 0.23014084507042254, height: 0.26785714285714285}
- {id: 5, label: ARM_A, length: 0.14927723766347858, volume: 0.10375586854460093,
  height: 0.693116883116883}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
