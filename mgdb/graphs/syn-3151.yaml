id: syn-3151
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17623047218091814, volume: 0.10748912130696998,
  height: 0.7334152334152333}
- {id: 1, label: LEG_B, length: 0.24932287377761894, volume: 0.25627910527521186,
  height: 0.25955955955955956}
- {id: 2, label: HEAD, length: 0.08286148273002844, volume: 0.12222307046339415, height: 0.8910969793322733}
- {id: 3, label: BODY, length: 0.07723097650432002, volume: 0.18428887701351246, height: 0.6489136195018549}
- {id: 4, label: ARM_A, length: 0.19010938355397278, volume: 0.09474005649286203,
  height: 0.8310810810810809}
- {id: 5, label: LEG_A, length: 0.22424481125314166, volume: 0.23497976944804944,
  height: 0.2703681942812379}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
