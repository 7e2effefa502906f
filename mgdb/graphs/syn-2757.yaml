id: syn-2757
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+legs_together+a_pose+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: legs_together
  left_arm_pose: a_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02871111939956549, volume: 0.0005101520253035404,
  height: 0.7961847389558234}
- {id: 1, label: ARM_B, length: 0.2267859635859842, volume: 0.08917457402305887, height: 0.8226047045324156}
- {id: 2, label: BODY_LEGS, length: 0.4076291642549259, volume: 0.7151311090705029,
  height: 0.3693631669535284}
- {id: 3, label: UNLABELED, length: 0.01650623070428472, volume: 0.00744821956943169,
  height: 0.7951807228915664}
- {id: 4, label: HEAD, length: 0.09915232381566406, volume: 0.10254055708601163, height: 0.9036144578313253}
- {id: 5, label: ARM_A, length: 0.2212151982395755, volume: 0.08519538822569125, height: 0.7396035755926934}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
