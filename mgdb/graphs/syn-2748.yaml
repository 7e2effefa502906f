id: syn-2748
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+legs_together+t_pose+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: legs_together
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02872171824123565, volume: 0.0005088022794342119,
  height: 0.7961847389558234}
- {id: 1, label: ARM_B, length: 0.22686968266665158, volume: 0.0879210338862318, height: 0.8226047045324156}
- {id: 2, label: BODY_LEGS, length: 0.4034318650285166, volume: 0.712017909840236,
  height: 0.3693631669535284}
- {id: 3, label: UNLABELED, length: 0.016512324055204662, volume: 0.007428513279739492,
  height: 0.7951807228915664}
- {id: 4, label: HEAD, length: 0.09918892635166156, volume: 0.10298158135748446, height: 0.9036144578313253}
- {id: 5, label: ARM_A, length: 0.22527548365672978, volume: 0.08914215935687392,
  height: 0.8430564362714014}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
