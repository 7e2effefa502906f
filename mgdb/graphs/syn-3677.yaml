id: syn-3677
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.21152320829199986, volume: 0.13796449569039332,
  height: 0.5742187500000001}
- {id: 1, label: LEG_B, length: 0.1780021428086081, volume: 0.08967406815457506, height: 0.1674107142857143}
- {id: 2, label: LEG_A, length: 0.11351270566152158, volume: 0.16890233460813978,
  height: 0.4077380952380952}
- {id: 3, label: BODY_ARM, length: 0.08024501195203408, volume: 0.15343341514926653,
  height: 0.6008184523809523}
- {id: 4, label: HEAD_UPARM, length: 0.12102107860654192, volume: 0.18711113648039274,
  height: 0.8515625}
- {id: 5, label: LEG_A, length: 0.29569585267929444, volume: 0.2629145499172328, height: 0.24937996031746026}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
