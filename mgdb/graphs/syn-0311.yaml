id: syn-0311
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: BODY_LEGS, length: 0.42804380442162177, volume: 0.7024693228298743,
  height: 0.35956416464891033}
- {id: 1, label: ARM_B, length: 0.22519429588494963, volume: 0.09498560824117559,
  height: 0.7772486772486773}
- {id: 2, label: HEAD, length: 0.11356946547840803, volume: 0.11649750037873052, height: 0.9000000000000002}
- {id: 3, label: BODY, length: 0.019458038175753152, volume: 0.014997727617027726,
  height: 0.7857142857142857}
- {id: 4, label: ARM_A, length: 0.21373439603926736, volume: 0.07104984093319194,
  height: 0.855665024630542}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
