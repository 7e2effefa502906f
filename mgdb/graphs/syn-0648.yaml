id: syn-0648
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18878322655710952, volume: 0.09951538374845036,
  height: 0.8770424836601309}
- {id: 1, label: LEG_B, length: 0.23864414853924282, volume: 0.24422405049025137,
  height: 0.26666666666666655}
- {id: 2, label: BODY, length: 0.0807955869966056, volume: 0.21210413614335627, height: 0.6605902777777778}
- {id: 3, label: HEAD, length: 0.08069241961224034, volume: 0.12149216724895752, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.22942350206048331, volume: 0.21931702918967655,
  height: 0.2777777777777778}
- {id: 5, label: ARM_A, length: 0.1816611162343184, volume: 0.10334723317930802, height: 0.7226702508960573}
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
